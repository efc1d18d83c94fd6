# expect: 34_unknown_robot_link.yaml:14:29: error: actor 'robot' has no link 'tol' (did you mean 'tool'?)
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
  tip: {actor: robot, bone: tol}
