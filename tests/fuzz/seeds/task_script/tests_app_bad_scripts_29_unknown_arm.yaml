# expect: 29_unknown_arm.yaml:3:57: error: unknown arm 'middle'; arms are left and right
actors:
  - {name: human, asset: ../files/box.glb, arms: [left, middle]}
