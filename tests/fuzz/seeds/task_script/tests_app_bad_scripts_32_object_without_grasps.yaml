# expect: 32_object_without_grasps.yaml:7:13: error: object 'cup' has no grasp set: give it 'grasps: FILE' (line 5)
props:
  - {name: table, asset: ../files/box.glb}
objects:
  - {name: cup, asset: ../files/tri.obj, on: {surface: table}}
tasks:
  - pick up cup
