# expect: grasp_files/non_unit_quaternion.yaml:11:27: error: orientation_wxyz of left_hand of grasp 0 is not a unit quaternion: its norm is 0.866025 (at most 0.0001 from 1)
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0], top: 0.72}
actors:
  - {name: human, asset: ../../../assets/human/human.glb}
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: grasp_files/non_unit_quaternion.yaml, on: {surface: table}}
