# expect: 18_position_not_number.yaml:3:60: error: position of prop 'table': expected a length (m, cm or mm; default m), got 'high'
props:
  - {name: table, asset: ../files/box.glb, position: [0.5, high, 0]}
