grasps:
  - {name: side, arms: 1
