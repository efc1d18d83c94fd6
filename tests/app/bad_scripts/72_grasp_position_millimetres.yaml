# expect: grasp_files/millimetres.yaml:10:23: error: position of left_hand of grasp 0 is 50 m from the object's origin; grasp positions are metres
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0], top: 0.72}
actors:
  - {name: human, asset: ../../../assets/human/human.glb}
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: grasp_files/millimetres.yaml, on: {surface: table}}
