# expect: 100_grasps_auto_in_a_list.yaml:5:50: error: grasps of object 'cup' must be a single value, not a list or map
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0]}
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: [auto], on: {surface: table}}
