# expect: 35_empty_script.yaml:1:1: error: the task script is empty; it needs at least a scene (see docs/task-scripts.md)
# nothing but a comment
