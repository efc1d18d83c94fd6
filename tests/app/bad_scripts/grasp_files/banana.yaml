# A bad grasp set of the bad-script corpus (tests/app/bad_scripts), one fault each.
object: cup
counts: {total: 2, one_arm: 2, two_arm: 0, three_arm: 0}
grasps: [1, banana]
