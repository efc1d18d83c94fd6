# expect: 43_gltf_buffer_missing.yaml:3:26: error: asset of prop 'table' '../files/missing_buffer.gltf': its buffer file 'missing.bin' does not exist
props:
  - {name: table, asset: ../files/missing_buffer.gltf}
