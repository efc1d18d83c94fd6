# expect: 24_unknown_unit.yaml:3:55: error: position of prop 'table': unknown unit 'inch' in '3 inch'; expected a length (m, cm or mm; default m)
props:
  - {name: table, asset: ../files/box.glb, position: [3 inch, 0, 0]}
