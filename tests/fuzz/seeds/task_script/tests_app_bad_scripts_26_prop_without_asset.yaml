# expect: 26_prop_without_asset.yaml:3:5: error: prop 'table' needs 'asset'
props:
  - {name: table, position: [0, 0, 0]}
