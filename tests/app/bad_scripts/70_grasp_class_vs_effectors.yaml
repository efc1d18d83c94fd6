# expect: grasp_files/class_vs_effectors.yaml:18:7: error: grasp 1 is two_arm (2 effectors) but lists 1
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0], top: 0.72}
actors:
  - {name: human, asset: ../../../assets/human/human.glb}
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: grasp_files/class_vs_effectors.yaml, on: {surface: table}}
