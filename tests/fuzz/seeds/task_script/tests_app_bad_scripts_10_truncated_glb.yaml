# expect: 10_truncated_glb.yaml:4:12: error: asset of prop 'table' '../files/truncated.glb': it is truncated: the header says 432 bytes, the file has 412
props:
  - name: table
    asset: ../files/truncated.glb
