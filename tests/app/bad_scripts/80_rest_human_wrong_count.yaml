# expect: 80_rest_human_wrong_count.yaml:3:79: error: rest of actor 'human' gives 8 joint angles, but its 1 arm has 7 (per arm: shoulder flexion, abduction, rotation, elbow flexion, supination, wrist flexion, radial deviation)
actors:
  - {name: human, asset: ../../../assets/human/human.glb, arms: [left], rest: [0, 0, 0, 0, 0, 0, 0, 0]}
