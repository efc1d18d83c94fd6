# expect: 42_urdf_mesh_missing.yaml:3:25: error: urdf of actor 'robot' '../files/mesh_missing.urdf': link 'base' names mesh 'meshes/base.stl', which does not exist
actors:
  - {name: robot, urdf: ../files/mesh_missing.urdf}
