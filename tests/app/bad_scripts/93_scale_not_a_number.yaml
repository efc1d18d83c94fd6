# expect: 93_scale_not_a_number.yaml:3:51: error: scale of prop 'table': unknown unit 'x' in '2x'; expected a plain number
props:
  - {name: table, asset: ../files/box.glb, scale: 2x}
