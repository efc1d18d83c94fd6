# expect: 99_grasps_auto_no_hands.yaml:10:13: error: object 'cup' has 'grasps: auto', but no grasp set can be generated here: actor 'human' has no rig file beside its model; robot 'robot' has no gripper fingers (movable joints off the chain to link 'tool'); give it a grasp file ('grasps: NAME.grasps.yaml')
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0]}
actors:
  - {name: human, asset: ../files/box.glb, seat: {swivel: true}}
  - {name: robot, urdf: ../files/arm.urdf, position: [0.9, 0.4, 0.72]}
objects:
  - name: cup
    asset: ../files/tri.obj
    grasps: auto
    on: {surface: table, at: [0.45, 0.10]}
tasks:
  - pick up cup
