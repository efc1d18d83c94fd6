# The quick-start demo (scripts/demo): the glasses scene of the paper's Fig. 1 (Koga et al. 1994): the seated human takes the eye glasses from the table
# with both hands and puts them on. The glasses lie with their temples towards him.
name: demo
fps: 24
camera: {position: [1.9, -1.5, 1.5], look_at: [0.35, 0.0, 0.95], fov: 40}
props:
  - {name: table, asset: ../props/table.glb, position: [0.62, 0, 0]}
  - {name: chair, asset: ../props/swivel_chair.glb, position: [0, 0, 0]}
actors:
  - name: human
    asset: ../human/human.glb          # VRM bone names; origin on the floor under the chair's axis
    position: [0, 0, 0]                # faces +X, towards the table
    seat: {swivel: true, prop: chair}
    arms: [left, right]
    rest: arms_out                     # the non-obstructive configuration
objects:
  - name: glasses
    asset: ../props/glasses.glb
    grasps: ../props/glasses.grasps.yaml
    on: {surface: table, at: [-0.27, 0.08], yaw: 0}
sites:
  # Where worn glasses sit (assets/human/human.rig.yaml, sites.glasses_worn).
  head: {actor: human, bone: head, offset: [0.04785, 0, 0.0769]}
tasks:
  - put glasses on head
