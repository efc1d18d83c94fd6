# expect: 87_scale_non_uniform_object.yaml:3:70: error: scale of object 'cup' must be one number: a grasp set must not be sheared
objects:
  - {name: cup, asset: ../files/tri.obj, position: [0, 0, 1], scale: [1, 1, 2]}
