# expect: 79_rest_unknown_human_posture.yaml:3:65: error: unknown rest configuration 'arms_ot' for actor 'human' (did you mean 'arms_out'?); a human has 'arms_out', 'arms_down', or give the joint values as a list
actors:
  - {name: human, asset: ../../../assets/human/human.glb, rest: arms_ot}
