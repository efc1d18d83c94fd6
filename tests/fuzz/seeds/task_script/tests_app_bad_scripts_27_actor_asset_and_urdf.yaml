# expect: 27_actor_asset_and_urdf.yaml:3:44: error: actor 'robot' has both 'asset' (a humanoid) and 'urdf' (a robot); give one
actors:
  - {name: robot, asset: ../files/box.glb, urdf: ../files/arm.urdf}
