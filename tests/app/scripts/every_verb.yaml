# Every verb, as a sentence and in its map form, and every placement form.
name: every_verb
fps: 30 fps
props:
  table: {asset: ../files/box.glb, position: [0.5, 0, 0], yaw: 90, top: 72 cm}
  shelf: {asset: ../files/box.glb, position: [0, 0.8, 0], rpy: [0, 0, 180 deg]}
actors:
  human: {asset: ../files/box.glb, seat: {swivel: yes, prop: shelf}, arms: [right]}
  robot: {urdf: ../files/arm3.urdf, position: [0.9, 0.4, 0.72], rest: [45, -30 deg, 10 cm]}
objects:
  cup: {asset: ../files/tri.obj, grasps: ../files/grasps.yaml, on: {surface: table, at: [10 cm, -50 mm]}}
  book: {asset: ../files/box.glb, grasps: ../files/grasps.yaml, position: [0.2, 0.3, 0.9], rpy: [90, 0, 0]}
sites:
  tray: {prop: table, offset: [0.1, 0.2, 0.72]}
  above: {position: [0.4, 0.0, 1.2], yaw: 45}
  gripper: {actor: robot, bone: tool}
tasks:
  - put cup on tray
  - {put: cup, on: tray}
  - move cup to above
  - move the cup to [0.4, 0.1, 1.0] rpy [0, 0, 90]
  - {move: cup, to: {position: [0.4, 0.1, 1.0], rpy: [0, 0, 90]}}
  - give cup to robot
  - {give: cup, to: robot}
  - pick up book
  - {pick up: book}
  - place book on table at [0.2, -0.1] yaw 30
  - {place: book, on: table, at: [0.2, -0.1], yaw: 30}
  - hold book
  - {hold: book}
