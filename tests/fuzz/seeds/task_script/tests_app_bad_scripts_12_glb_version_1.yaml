# expect: 12_glb_version_1.yaml:3:26: error: asset of prop 'table' '../files/version1.glb': it is GLB version 1; only 2 is supported
props:
  - {name: table, asset: ../files/version1.glb}
