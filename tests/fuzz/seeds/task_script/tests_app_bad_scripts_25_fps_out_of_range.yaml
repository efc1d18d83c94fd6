# expect: 25_fps_out_of_range.yaml:3:6: error: fps is 1000; frame rates are between 1 and 240
name: fast
fps: 1000
