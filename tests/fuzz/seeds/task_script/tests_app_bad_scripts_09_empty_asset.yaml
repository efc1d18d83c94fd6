# expect: 09_empty_asset.yaml:3:26: error: asset of prop 'table' '../files/empty.glb': it is empty
props:
  - {name: table, asset: ../files/empty.glb}
