# expect: 19_position_two_numbers.yaml:3:54: error: position of prop 'table' must be 3 numbers [x, y, z] in metres, got 2 numbers
props:
  - {name: table, asset: ../files/box.glb, position: [0.5, 0]}
