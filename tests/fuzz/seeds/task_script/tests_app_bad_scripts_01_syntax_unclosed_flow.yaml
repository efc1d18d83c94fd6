# expect: 01_syntax_unclosed_flow.yaml:4:1: error: YAML syntax: a '{' is not closed by a '}' before this point
name: x
camera: {position: [1, 2, 3], look_at: [0, 0, 0]
fps: 24
