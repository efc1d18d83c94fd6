# The DESIGN.md sketch, verbatim in form, with the test's own small asset files.
name: glasses_on_head
fps: 24
camera: {position: [1.9, -1.5, 1.5], look_at: [0.2, 0.0, 0.9], fov: 40}
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0]}
actors:
  - name: human
    asset: ../files/box.glb          # skinned; humanoid bone names (or a name map)
    seat: {swivel: true}
    arms: [left, right]
    rest: arms_out                   # the non-obstructive configuration
  - name: robot
    urdf: ../files/arm.urdf
    position: [0.9, 0.4, 0.72]
objects:
  - name: glasses
    asset: ../files/tri.obj
    grasps: ../files/grasps.yaml
    on: {surface: table, at: [0.45, 0.10], yaw: 90}
sites:
  head: {actor: human, bone: head, offset: [0, 0.09, 0.03]}
tasks:
  - put glasses on head
