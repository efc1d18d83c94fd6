# A bad grasp set of the bad-script corpus (tests/app/bad_scripts), one fault each.
object: cup
counts: {total: 1, one_arm: 1, two_arm: 0, three_arm: 0}
grasps:
  - id: 0
    class: one_arm
    family: top
    effectors:
      - effector: gripper
        position: [0, 0, 0.06]
        orientation_wxyz: [0, 1, 0, 0]
        posture: closed
        fingers: {finger1_joint: 0.3, finger2_joint: 0.3, finger3_joint: 0.3}
