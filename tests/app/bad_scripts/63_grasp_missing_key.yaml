# expect: grasp_files/missing_key.yaml:9:9: error: an effector of grasp 0 needs 'posture'
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0], top: 0.72}
actors:
  - {name: human, asset: ../../../assets/human/human.glb}
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: grasp_files/missing_key.yaml, on: {surface: table}}
