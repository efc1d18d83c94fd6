# expect: 94_timing_unknown_key.yaml:4:3: error: unknown key 'fitts_intercep_s' in timing (did you mean 'fitts_intercept_s'?)
name: x
timing:
  fitts_intercep_s: 0.1
