# expect: grasp_files/ids_out_of_order.yaml:14:9: error: grasp ids count 0, 1, 2, ... in file order: this is grasp 1, its id is 2
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0], top: 0.72}
actors:
  - {name: human, asset: ../../../assets/human/human.glb}
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: grasp_files/ids_out_of_order.yaml, on: {surface: table}}
