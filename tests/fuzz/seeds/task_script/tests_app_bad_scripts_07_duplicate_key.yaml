# expect: 07_duplicate_key.yaml:4:1: error: duplicate key 'name' in the task script (first given at line 2)
name: first
fps: 24
name: second
