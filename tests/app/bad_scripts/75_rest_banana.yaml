# expect: 75_rest_banana.yaml:3:50: error: unknown rest configuration 'banana' for actor 'robot'; this robot has 'home', or give the joint values as a list
actors:
  - {name: robot, urdf: ../files/arm.urdf, rest: banana}
