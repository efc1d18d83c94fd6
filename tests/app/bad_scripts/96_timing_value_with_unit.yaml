# expect: 96_timing_value_with_unit.yaml:4:19: error: timing finger_close_s: unknown unit 'ms' in '300 ms'; expected a plain number of s (the unit is in the key's name)
name: x
timing:
  finger_close_s: 300 ms
