# expect: 91_robot_scaled.yaml:3:44: error: actor 'robot' is a URDF robot, in URDF's metres: scale its meshes with the URDF's own <mesh scale="...">
actors:
  - {name: robot, urdf: ../files/arm.urdf, units: cm}
