# A two-grasp set used by the tests (its format is documented in docs/grasp-sets.md).
grasps:
  - {name: side, arms: 1, position: [0, 0.05, 0.02], rpy: [0, 0, 90]}
  - {name: top, arms: 1, position: [0, 0, 0.06], rpy: [180, 0, 0]}
