# A bad grasp set of the bad-script corpus (tests/app/bad_scripts), one fault each.
object: cup
counts: {total: 2, one_arm: 2, two_arm: 0, three_arm: 0}
grasps:
  - id: 0
    class: one_arm
    family: side
    effectors:
      - effector: left_hand
        position: [0, 0.05, 0.02]
        orientation_wxyz: [0.707106781, 0, 0, 0.5]
        posture: palm
        fingers: {thumbMetacarpal: 0.15, thumbProximal: 0, thumbDistal: 0, indexProximal: 0.1, indexSpread: 0, indexIntermediate: 0.12, indexDistal: 0.06, middleProximal: 0.1, middleSpread: 0, middleIntermediate: 0.12, middleDistal: 0.06, ringProximal: 0.1, ringSpread: 0, ringIntermediate: 0.12, ringDistal: 0.06, littleProximal: 0.1, littleSpread: 0, littleIntermediate: 0.12, littleDistal: 0.06}
  - id: 1
    class: one_arm
    family: side
    effectors:
      - effector: right_hand
        position: [0, -0.05, 0.02]
        orientation_wxyz: [0.707106781, 0, 0, -0.707106781]
        posture: palm
        fingers: {thumbMetacarpal: 0.15, thumbProximal: 0, thumbDistal: 0, indexProximal: 0.1, indexSpread: 0, indexIntermediate: 0.12, indexDistal: 0.06, middleProximal: 0.1, middleSpread: 0, middleIntermediate: 0.12, middleDistal: 0.06, ringProximal: 0.1, ringSpread: 0, ringIntermediate: 0.12, ringDistal: 0.06, littleProximal: 0.1, littleSpread: 0, littleIntermediate: 0.12, littleDistal: 0.06}
