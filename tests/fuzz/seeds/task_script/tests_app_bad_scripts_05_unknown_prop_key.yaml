# expect: 05_unknown_prop_key.yaml:3:44: error: unknown key 'postion' in prop 'table' (did you mean 'position'?)
props:
  - {name: table, asset: ../files/box.glb, postion: [0, 0, 0]}
