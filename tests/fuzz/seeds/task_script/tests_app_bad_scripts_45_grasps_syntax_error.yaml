# expect: ../files/broken_grasps.yaml:3:1: error: YAML syntax: a '{' is not closed by a '}' before this point
props:
  - {name: table, asset: ../files/box.glb}
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: ../files/broken_grasps.yaml, on: {surface: table}}
