# expect: 03_syntax_bad_indent.yaml:5:2: error: YAML syntax: this line's indentation does not match the keys above it
name: x
camera:
  position: [1, 2, 3]
 look_at: [0, 0, 0]
