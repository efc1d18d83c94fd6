# expect: 31_object_without_placement.yaml:3:5: error: object 'cup' needs a placement: 'on: {surface: PROP, at: [x, y]}' or 'position: [x, y, z]'
objects:
  - {name: cup, asset: ../files/tri.obj, grasps: ../files/grasps.yaml}
