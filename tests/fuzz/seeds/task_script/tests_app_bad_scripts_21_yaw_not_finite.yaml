# expect: 21_yaw_not_finite.yaml:3:49: error: yaw of prop 'table': '.nan' is not a finite number; expected an angle (deg or rad; default deg)
props:
  - {name: table, asset: ../files/box.glb, yaw: .nan}
