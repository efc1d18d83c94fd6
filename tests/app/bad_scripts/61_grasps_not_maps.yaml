# expect: grasp_files/banana.yaml:4:10: error: grasp 0 must be a map with the keys id, class, family, effectors
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0], top: 0.72}
actors:
  - {name: human, asset: ../../../assets/human/human.glb}
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: grasp_files/banana.yaml, on: {surface: table}}
