# expect: 86_scale_absurd.yaml:3:51: error: scale of prop 'table' is 25400, outside 0.0001 to 10000 (for a model in other units say units: m, cm, mm, in or ft)
props:
  - {name: table, asset: ../files/box.glb, scale: 25400}
