# expect: 74_rest_unknown_robot_configuration.yaml:3:70: error: unknown rest configuration 'verticle' for actor 'robot' (did you mean 'vertical'?); this robot has 'home', 'vertical', or give the joint values as a list
actors:
  - {name: robot, urdf: ../../../assets/robots/arm6/arm6.urdf, rest: verticle}
