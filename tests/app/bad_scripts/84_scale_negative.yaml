# expect: 84_scale_negative.yaml:3:55: error: scale of prop 'table' is -2; a scale is a positive factor (0.0001 to 10000)
props:
  - {name: table, asset: ../files/box.glb, scale: [1, -2, 1]}
