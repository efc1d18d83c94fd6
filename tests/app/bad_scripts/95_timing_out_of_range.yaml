# expect: 95_timing_out_of_range.yaml:3:33: error: timing fitts_slope_s_per_bit is 0 s/bit, outside (0, 1] s/bit for Fitts' law slope b
name: x
timing: {fitts_slope_s_per_bit: 0}
