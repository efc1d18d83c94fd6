# expect: 58_stray_comma.yaml:2:1: error: YAML syntax: unexpected ',' (a ',' separates items only inside [...] or {...})
, props:
  - {name: table, asset: ../files/box.glb}
