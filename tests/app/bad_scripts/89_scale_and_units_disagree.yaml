# expect: 89_scale_and_units_disagree.yaml:3:44: error: scale 0.1 of prop 'table' disagrees with its units: cm (scale 0.01); give one of the two
props:
  - {name: table, asset: ../files/box.glb, scale: 0.1, units: cm}
