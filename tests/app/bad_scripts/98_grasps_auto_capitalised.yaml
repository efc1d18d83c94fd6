# expect: 98_grasps_auto_capitalised.yaml:5:50: error: grasps of object 'cup' is 'Auto'; a generated set is 'grasps: auto' (lower case), a file is named with its extension (NAME.grasps.yaml)
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0]}
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: Auto, on: {surface: table}}
