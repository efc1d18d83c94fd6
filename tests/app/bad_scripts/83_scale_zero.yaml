# expect: 83_scale_zero.yaml:3:51: error: scale of prop 'table' is 0; a scale is a positive factor (0.0001 to 10000)
props:
  - {name: table, asset: ../files/box.glb, scale: 0}
