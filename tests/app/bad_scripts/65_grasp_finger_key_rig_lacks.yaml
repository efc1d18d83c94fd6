# expect: grasp_files/finger_key_rig_lacks.yaml:13:96: error: finger key 'indexSpred' of left_hand of grasp 0 is not a finger DOF of the left arm of actor 'human' (did you mean 'indexSpread'?) (human.rig.yaml has thumbMetacarpal, thumbProximal, thumbDistal, indexSpread, indexProximal, indexIntermediate, indexDistal, middleSpread, middleProximal, middleIntermediate, middleDistal, ringSpread, ringProximal, ringIntermediate, ringDistal, littleSpread, littleProximal, littleIntermediate, littleDistal)
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0], top: 0.72}
actors:
  - {name: human, asset: ../../../assets/human/human.glb}
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: grasp_files/finger_key_rig_lacks.yaml, on: {surface: table}}
