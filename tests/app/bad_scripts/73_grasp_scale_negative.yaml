# expect: grasp_files/scaled_unknown.yaml:3:8: error: scale must be positive (the uniform object scale the poses were made for)
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0], top: 0.72}
actors:
  - {name: human, asset: ../../../assets/human/human.glb}
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: grasp_files/scaled_unknown.yaml, on: {surface: table}}
