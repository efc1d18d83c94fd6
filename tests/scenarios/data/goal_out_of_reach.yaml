# Infeasible variant of glasses_on_head (tests/scenarios): the goal site is far beyond the seated human's reach; planning must fail with exit 1, naming the stage, within the time limit.
name: goal_out_of_reach
fps: 24
props:
  - {name: table, asset: ../../../assets/props/table.glb, position: [0.8, 0, 0]}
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
    grasps: ../../../assets/props/glasses.grasps.yaml
    on: {surface: table, at: [-0.27, 0.08], yaw: 0}
sites:
  goal: {position: [2.5, 0.0, 1.0]}
tasks:
  - move glasses to goal
