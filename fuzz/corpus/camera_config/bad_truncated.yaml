# Cameras of the testbed (read by grasp::sim::LoadCameraConfig; docs/rendering.md).
# World frame W: z up, the table top is the plane z = 0, its centre the origin. SI units.
# Camera frame C (OpenCV): z_C along the optical axis, x_C right, y_C down in the image.
# Every field is required; unknown fields are errors.

# The single-view depth camera the planner sees the scene with (a Kinect/RealSense-class
# structured-light sensor at about 0.7 m).
depth_camera:
  intrinsics:
    width: 640      # image columns [px]
    height: 480     # image rows [px]
    fx: 525.0       # focal length along u [px] (VGA Kinect v1: 525; horizontal FOV ~62 deg)
    fy: 525.0       # focal length along v [px]
    cx: 319.5       # principal point u [px] (image centre)
    cy: 239.5       # principal point v [px]
    near_m: 0.1     # closest measurable depth [m]; nearer surfaces read 0
    far_m: 3.0      # farthest measurable depth [m]; farther surfaces read 0
  pose:             # the camera looks at target_m from an orbit around it
    target_m: [0.0, 0.0, 0.05]  # point on the optical axis [m]: 5 cm above the table centre
    distance_m: 0.7             # eye-to-target distance [m]
    azimuth_deg: 0.0            # direction of view about z_W: 0 = from -x_W looking toward +x_W
    elevation_deg: 45.0         # eye height angle above the table plane [deg]
  noise:
    enabled: true                # false gives the exact depth buffer
    # Axial noise sigma(z) = sigma_constant_m + sigma_quadratic_per_m * z^2 (z in m): about
    # 1.4 mm at 0.7 m, in line with Kinect measu