# expect: 85_scale_not_finite.yaml:3:51: error: scale of prop 'table': '.inf' is not a finite number; expected a plain number
props:
  - {name: table, asset: ../files/box.glb, scale: .inf}
