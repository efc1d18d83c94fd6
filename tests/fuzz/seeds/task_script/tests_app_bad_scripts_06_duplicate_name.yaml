# expect: 06_duplicate_name.yaml:5:12: error: duplicate name 'table': already the prop at line 3, column 12
props:
  - {name: table, asset: ../files/box.glb}
objects:
  - {name: table, asset: ../files/tri.obj, position: [0, 0, 1]}
