# expect: grasp_files/unknown_key.yaml:8:5: error: unknown key 'arms' in grasp 0; the keys are id, class, family, effectors
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0], top: 0.72}
actors:
  - {name: human, asset: ../../../assets/human/human.glb}
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: grasp_files/unknown_key.yaml, on: {surface: table}}
