# expect: 50_camera_looks_at_itself.yaml:2:40: error: the camera looks at its own position
camera: {position: [1, 1, 1], look_at: [1, 1, 1]}
