# expect: 20_position_in_millimetres.yaml:3:55: error: position of prop 'table' is 550 metres, outside the 100 m scene limit (lengths are in metres: write '550 mm' for millimetres)
props:
  - {name: table, asset: ../files/box.glb, position: [550, 0, 0]}
