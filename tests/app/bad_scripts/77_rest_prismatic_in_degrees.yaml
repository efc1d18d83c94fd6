# expect: 77_rest_prismatic_in_degrees.yaml:3:58: error: rest value of prismatic joint 'slide': '45 deg' is an angle (deg or rad; default deg), but a length (m, cm or mm; default m) is expected here
actors:
  - {name: robot, urdf: ../files/arm3.urdf, rest: [0, 0, 45 deg]}
