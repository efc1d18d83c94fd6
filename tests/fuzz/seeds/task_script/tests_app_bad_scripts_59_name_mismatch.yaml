# expect: 59_name_mismatch.yaml:3:17: error: this entry is named 'table' by its key; a 'name' inside must match
props:
  table: {name: chair, asset: ../files/box.glb}
