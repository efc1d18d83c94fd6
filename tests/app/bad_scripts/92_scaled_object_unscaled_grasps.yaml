# expect: 92_scaled_object_unscaled_grasps.yaml:5:97: error: object 'glasses' is scaled by 0.5, but its grasp set '../files/grasps.yaml' was made for scale 1: its poses would miss the object; make the set for the scaled object, or declare 'scale: 0.5' in it if its poses are already for that size
actors:
  - {name: human, asset: ../files/box.glb}
objects:
  - {name: glasses, asset: ../files/tri.obj, grasps: ../files/grasps.yaml, position: [0, 0, 1], scale: 0.5}
