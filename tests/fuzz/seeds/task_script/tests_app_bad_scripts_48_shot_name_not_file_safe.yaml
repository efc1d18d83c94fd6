# expect: 48_shot_name_not_file_safe.yaml:2:7: error: name '../escape' must be usable as a file name: letters, digits, '_', '-' and '.', at most 64
name: ../escape
