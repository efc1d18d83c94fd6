# expect: 57_bool_expected.yaml:3:59: error: swivel must be true or false, got 'maybe'
actors:
  - {name: human, asset: ../files/box.glb, seat: {swivel: maybe}}
