# expect: 78_rest_prismatic_beyond_limit.yaml:3:58: error: rest value of joint 'slide' is 0.3 m, outside its limits [0, 0.25] m
actors:
  - {name: robot, urdf: ../files/arm3.urdf, rest: [0, 0, 30 cm]}
