# expect: 37_task_map_without_verb.yaml:15:6: error: this task has no verb ('pt' is not one (did you mean 'put'?)); a task map starts with put, move, give, pick up, place or hold
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0]}
actors:
  - {name: human, asset: ../files/box.glb, seat: {swivel: true}}
  - {name: robot, urdf: ../files/arm.urdf, position: [0.9, 0.4, 0.72]}
objects:
  - name: glasses
    asset: ../files/tri.obj
    grasps: ../files/grasps.yaml
    on: {surface: table, at: [0.45, 0.10], yaw: 90}
sites:
  head: {actor: human, bone: head, offset: [0, 0.09, 0.03]}
tasks:
  - {pt: glasses, on: head}
