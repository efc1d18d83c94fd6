# expect: 82_unclosed_quote_at_end.yaml:14:5: error: YAML syntax: this quote (") is never closed; the quoted text runs to the end of the file
props:
  - {name: table, asset: ../files/box.glb, position: [0.55, 0, 0]}
actors:
  - {name: human, asset: ../files/box.glb, seat: {swivel: true}}
objects:
  - name: glasses
    asset: ../files/tri.obj
    grasps: ../files/grasps.yaml
    on: {surface: table, at: [0.45, 0.10], yaw: 90}
sites:
  head: {actor: human, bone: head, offset: [0, 0.09, 0.03]}
tasks:
  - "put glasses on head