depth_camera: 3
