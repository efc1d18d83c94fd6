# expect: 53_give_to_unknown_actor.yaml:15:21: error: unknown actor 'robt' as who to give it to (did you mean 'robot'?)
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
  - give glasses to robt
