# expect: grasp_files/counts_disagree.yaml:3:29: error: counts.one_arm is 1 but the file has 2 grasps of that class
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0], top: 0.72}
actors:
  - {name: human, asset: ../../../assets/human/human.glb}
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: grasp_files/counts_disagree.yaml, on: {surface: table}}
