# expect: 04_unknown_top_key.yaml:3:1: error: unknown key 'prop' in the task script (did you mean 'props'?)
name: x
prop:
  - {name: table, asset: ../files/box.glb}
