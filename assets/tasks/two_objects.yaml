# A sequence on two objects (issue 10): the human moves the mug, which stands beside the
# glasses, out of the way to his right, then puts the glasses on. The object not acted on is an
# obstacle where it stands; the world carries over from one task to the next. Both objects stand
# near the table's edge, where a seated human reaches the table top (his wrist reaches about
# 0.58 m from the shoulder: about 0.45 m forward at table height).
name: two_objects
fps: 24
camera: {position: [1.9, -1.5, 1.5], look_at: [0.35, 0.0, 0.95], fov: 40}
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
objects:
  - name: mug
    asset: ../props/mug.glb
    grasps: ../props/mug.grasps.yaml
    on: {surface: table, at: [-0.25, -0.1], yaw: 90}   # handle towards the glasses
  - name: glasses
    asset: ../props/glasses.glb
    grasps: ../props/glasses.grasps.yaml
    on: {surface: table, at: [-0.27, 0.08], yaw: 0}   # as in glasses_on_head
sites:
  head: {actor: human, bone: head, offset: [0.04785, 0, 0.0769]}
tasks:
  - place mug on table at [-0.25, -0.3] yaw 90
  - put glasses on head
