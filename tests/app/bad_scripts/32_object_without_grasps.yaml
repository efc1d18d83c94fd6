# expect: 32_object_without_grasps.yaml:7:13: error: object 'cup' has no grasp file (line 5), and none can be generated: the scene has no actors; give it 'grasps: NAME.grasps.yaml'
props:
  - {name: table, asset: ../files/box.glb}
objects:
  - {name: cup, asset: ../files/tri.obj, on: {surface: table}}
tasks:
  - pick up cup
