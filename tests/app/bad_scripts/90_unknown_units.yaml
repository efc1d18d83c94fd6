# expect: 90_unknown_units.yaml:3:51: error: unknown units 'inch' of prop 'table'; a model's units are m, cm, mm, in or ft
props:
  - {name: table, asset: ../files/box.glb, units: inch}
