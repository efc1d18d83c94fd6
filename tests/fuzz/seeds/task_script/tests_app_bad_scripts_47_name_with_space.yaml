# expect: 47_name_with_space.yaml:3:12: error: prop name 'big table' is not a valid name (letters, digits, '_' and '-', starting with a letter or '_')
props:
  - {name: big table, asset: ../files/box.glb}
