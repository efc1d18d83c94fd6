# place_glasses (assets/tasks) with the glasses scaled 1.2 and `grasps: auto`: the glasses'
# grasp set is generated for the seated human's hands when the shot is loaded (tests/scenarios,
# issues 14 and 15; docs/grasp-sets.md "Generated sets"). The plan must pass the validator.
name: place_glasses_scaled_auto
fps: 24
props:
  - {name: table, asset: ../../../assets/props/table.glb, position: [0.62, 0, 0]}
  - {name: chair, asset: ../../../assets/props/swivel_chair.glb, position: [0, 0, 0]}
actors:
  - name: human
    asset: ../../../assets/human/human.glb
    position: [0, 0, 0]
    seat: {swivel: true, prop: chair}
    arms: [left, right]
    rest: arms_out
objects:
  - name: glasses
    asset: ../../../assets/props/glasses.glb
    grasps: auto
    scale: 1.2                         # the set is generated for the scaled glasses
    on: {surface: table, at: [-0.27, 0.08], yaw: 0}
tasks:
  - place glasses on table at [-0.30, 0.25]
