# expect: 30_arm_twice.yaml:3:57: error: arm 'left' is listed twice
actors:
  - {name: human, asset: ../files/box.glb, arms: [left, left]}
