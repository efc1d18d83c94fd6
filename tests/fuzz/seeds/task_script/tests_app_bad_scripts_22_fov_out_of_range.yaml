# expect: 22_fov_out_of_range.yaml:2:56: error: camera fov is 200; a vertical field of view is between 1 and 179 degrees
camera: {position: [2, 0, 1], look_at: [0, 0, 1], fov: 200}
