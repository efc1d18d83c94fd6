# expect: 23_fov_wrong_unit.yaml:2:56: error: camera fov: '40 m' is a length (m, cm or mm; default m), but an angle (deg or rad; default deg) is expected here
camera: {position: [2, 0, 1], look_at: [0, 0, 1], fov: 40 m}
