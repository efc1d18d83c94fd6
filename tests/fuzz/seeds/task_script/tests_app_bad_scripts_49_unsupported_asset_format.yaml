# expect: 49_unsupported_asset_format.yaml:3:26: error: asset of prop 'table' '../files/grasps.yaml': its format '.yaml' is not supported (expected one of .glb, .gltf, .obj, .fbx, .dae, .b3d, .ply, .stl, .3ds, .x)
props:
  - {name: table, asset: ../files/grasps.yaml}
