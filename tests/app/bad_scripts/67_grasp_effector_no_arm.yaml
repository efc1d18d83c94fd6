# expect: grasp_files/gripper_only.yaml:9:19: error: none of the 1 grasps can be used here: each needs an effector the scene has no arm for (this one needs gripper; the scene's arms end in left_hand, right_hand; human arms end in left_hand/right_hand, robots in gripper)
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0], top: 0.72}
actors:
  - {name: human, asset: ../../../assets/human/human.glb}
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: grasp_files/gripper_only.yaml, on: {surface: table}}
