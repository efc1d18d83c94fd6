# A hand-over (issue 10): the seated human takes the mug from the table and gives it to the robot
# across the table; the robot's gripper takes a grasp while the human still holds it, then the
# human lets go.
name: give_mug
fps: 24
camera: {position: [0.75, -2.4, 1.7], look_at: [0.75, 0.0, 0.85], fov: 45}
props:
  - {name: table, asset: ../props/table.glb, position: [0.62, 0, 0]}
  - {name: chair, asset: ../props/swivel_chair.glb, position: [0, 0, 0]}
actors:
  - name: human
    asset: ../human/human.glb
    position: [0, 0, 0]
    seat: {swivel: true, prop: chair}
    arms: [left, right]
    rest: arms_out
  - name: robot
    urdf: ../robots/arm6/arm6.urdf
    position: [1.27, 0, 0]             # on the floor across the table, facing the human
    yaw: 180
    rest: vertical
objects:
  - name: mug
    asset: ../props/mug.glb
    grasps: ../props/mug.grasps.yaml
    on: {surface: table, at: [-0.2, -0.15], yaw: 90}
tasks:
  - give mug to robot
