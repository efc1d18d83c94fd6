# expect: grasp_files/finger_out_of_limits.yaml:13:91: error: indexProximal of left_hand of grasp 0 is 2.1, outside its limits [-0.349066, 1.5708] (human.rig.yaml)
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0], top: 0.72}
actors:
  - {name: human, asset: ../../../assets/human/human.glb}
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: grasp_files/finger_out_of_limits.yaml, on: {surface: table}}
