# expect: 97_timing_not_a_map.yaml:3:9: error: timing must be a map of keys (fitts_intercept_s, fitts_slope_s_per_bit, default_target_width_m, min_human_duration_s, finger_close_s, finger_open_s, stagger_s, joint_metric_m_per_rad)
name: x
timing: [0.05, 0.12]
