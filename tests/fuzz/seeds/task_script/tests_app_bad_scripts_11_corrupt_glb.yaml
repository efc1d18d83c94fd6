# expect: 11_corrupt_glb.yaml:3:26: error: asset of actor 'human' '../files/corrupt.glb': it is not a binary glTF file (bad magic)
actors:
  - {name: human, asset: ../files/corrupt.glb}
