# expect: 46_reserved_name.yaml:3:12: error: object name 'on' is a word of the task sentences; choose another name
objects:
  - {name: on, asset: ../files/tri.obj, position: [0, 0, 1]}
