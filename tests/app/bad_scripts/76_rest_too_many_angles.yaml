# expect: 76_rest_too_many_angles.yaml:3:50: error: rest of actor 'robot' gives 11 joint values, but its robot (arm.urdf) has 1 movable joint: shoulder
actors:
  - {name: robot, urdf: ../files/arm.urdf, rest: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]}
