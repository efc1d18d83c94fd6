# The glasses scene with the table pulled within the seated human's reach (its near edge 0.22 m in
# front of the chair's axis): the human picks the glasses up and sets them down further to the
# left on the table. The smallest whole shot the planner solves end to end on the shipped assets
# (plan, validation, timing); see docs/manipulation.md for the scenes it does not solve yet.
name: place_glasses
fps: 24
camera: {position: [1.9, -1.5, 1.5], look_at: [0.3, 0.0, 0.9], fov: 40}
props:
  - {name: table, asset: ../props/table.glb, position: [0.62, 0, 0]}
  - {name: chair, asset: ../props/swivel_chair.glb, position: [0, 0, 0]}
actors:
  - name: human
    asset: ../human/human.glb
    position: [0, 0, 0]                # faces +X, towards the table
    seat: {swivel: true, prop: chair}
    arms: [left, right]
    rest: arms_out
objects:
  - name: glasses
    asset: ../props/glasses.glb
    grasps: ../props/glasses.grasps.yaml
    on: {surface: table, at: [-0.27, 0.08], yaw: 0}
tasks:
  - place glasses on table at [-0.30, 0.25]
