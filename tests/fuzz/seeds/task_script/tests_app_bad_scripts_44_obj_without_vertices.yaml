# expect: 44_obj_without_vertices.yaml:3:26: error: asset of prop 'table' '../files/not_a_mesh.obj': it is not a Wavefront OBJ mesh: it has no vertex ('v') lines
props:
  - {name: table, asset: ../files/not_a_mesh.obj}
