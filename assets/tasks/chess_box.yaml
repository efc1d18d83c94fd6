# The paper's Fig. 6 (Koga et al. 1994): the human's two arms and the robot carry the chess box
# together. Its grasp set has two-arm grasps (both human hands) and three-arm grasps (both
# hands and the robot's gripper on an end handle); the planner chooses and switches among them.
name: chess_box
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
    rest: vertical                     # arm6.limits.yaml: named_configurations.vertical
objects:
  - name: chess_box
    asset: ../props/chess_box.glb
    grasps: ../props/chess_box.grasps.yaml
    on: {surface: table, at: [-0.17, 0], yaw: 0}   # x = 0.45: its middle within the seated reach
sites:
  lifted: {position: [0.62, 0.0, 1.0], yaw: 0}     # towards the robot: beyond the reach of a two-hand squeeze
tasks:
  - move chess_box to lifted
