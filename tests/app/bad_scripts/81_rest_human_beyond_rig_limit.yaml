# expect: 81_rest_human_beyond_rig_limit.yaml:3:90: error: rest angle 4 of actor 'human' (flexion) is 170 deg, outside the rig's limits [0, 150] deg
actors:
  - {name: human, asset: ../../../assets/human/human.glb, arms: [right], rest: [0, 0, 0, 170, 0, 0, 0]}
