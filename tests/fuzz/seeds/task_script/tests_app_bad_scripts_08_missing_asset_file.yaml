# expect: 08_missing_asset_file.yaml:3:26: error: asset of prop 'table' '../files/no_such_table.glb': it does not exist
props:
  - {name: table, asset: ../files/no_such_table.glb}
