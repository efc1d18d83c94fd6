# expect: 41_invalid_urdf.yaml:3:25: error: urdf of actor 'robot' '../files/bad.urdf': it is not a valid URDF robot description
actors:
  - {name: robot, urdf: ../files/bad.urdf}
