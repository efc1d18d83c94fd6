# expect: 88_scale_non_uniform_actor.yaml:3:51: error: scale of actor 'human' must be one number: a skinned rig must not be sheared
actors:
  - {name: human, asset: ../files/box.glb, scale: [1, 2, 1]}
