# The bar-swap example of the paper (§3.2): the bar lies across the table with its red grip to
# the human's left and its blue grip to his right; the goal turns it end for end, over the top
# in front of him (a half turn about the line he looks along: red grip now at -Y, the bar the
# other way up). No one hand turns it half a turn, so the hands take it from each other on the
# way (regrasps, one hand always holding). Turning it flat instead (yaw 90 -> 270) swings an
# end into his body or out of reach; see docs/manipulation.md.
name: bar_swap
fps: 24
camera: {position: [2.0, -1.3, 1.6], look_at: [0.4, 0.0, 0.9], fov: 40}
props:
  - {name: table, asset: ../props/table.glb, position: [0.62, 0, 0]}
  - {name: chair, asset: ../props/swivel_chair.glb, position: [0, 0, 0]}
actors:
  - name: human
    asset: ../human/human.glb
    position: [0, 0, 0]
    seat: {swivel: true, prop: chair}
    arms: [left, right]
    rest: arms_out
objects:
  - name: bar
    asset: ../props/bar.glb
    grasps: ../props/bar.grasps.yaml
    on: {surface: table, at: [-0.25, 0], yaw: 90}   # along the world Y axis, red grip at +Y
sites:
  swapped: {position: [0.45, 0.0, 0.95], rpy: [180, 0, 270]}   # the same line, red grip at -Y
tasks:
  - move bar to swapped
