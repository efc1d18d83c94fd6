# expect: grasp_files/unknown_posture.yaml:12:18: error: unknown posture 'plam' for the left arm of actor 'human' (did you mean 'palm'?); human.rig.yaml has fist, open, palm, pinch, wrap_30mm, wrap_82mm
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0], top: 0.72}
actors:
  - {name: human, asset: ../../../assets/human/human.glb}
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: grasp_files/unknown_posture.yaml, on: {surface: table}}
