# expect: 54_task_not_sentence.yaml:15:5: error: a task is a sentence ('put glasses on head') or a map ({put: glasses, on: head})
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
  - [put, glasses]
