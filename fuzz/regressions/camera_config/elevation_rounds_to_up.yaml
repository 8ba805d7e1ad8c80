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
    elevation_deg: 89.99999999999999        # eye height angle above the table plane [deg]
  noise:
    enabled: true                # false gives the exact depth buffer
    # Axial noise sigma(z) = sigma_constant_m + sigma_quadratic_per_m * z^2 (z in m): about
    # 1.4 mm at 0.7 m, in line with Kinect measurements (Nguyen, Izadi, Lovell 2012: 1.2 mm +
    # 1.9 mm/m^2 (z - 0.4)^2).
    sigma_constant_m: 0.0008     # [m]
    sigma_quadratic_per_m: 0.0012  # [1/m]
    # Surfaces seen edge-on return nothing: the dropout probability is 0 below
    # grazing_start_deg (angle between the viewing ray and the surface normal), rises linearly
    # and is 1 from grazing_full_deg.
    grazing_start_deg: 70.0      # [deg]
    grazing_full_deg: 85.0       # [deg]
    random_dropout_probability: 0.005  # chance that any valid pixel is lost, in [0, 1]

# The colour camera off-screen snapshots are rendered with (not seen by the method).
colour_camera:
  intrinsics:
    width: 640
    height: 480
    fx: 600.0       # a little narrower than the depth camera: the object fills more of the image
    fy: 600.0
    cx: 319.5
    cy: 239.5
    near_m: 0.05
    far_m: 5.0
  pose:
    target_m: [0.0, 0.0, 0.08]
    distance_m: 0.75
    azimuth_deg: 30.0           # from the front-left, so the hand's closing axis is visible
    elevation_deg: 35.0
  supersampling: 3              # render 3x larger and average 3x3 blocks (anti-aliasing), 1..8
  background_rgb: [0.93, 0.94, 0.96]  # where nothing is seen, components in [0, 1]
  ambient_rgb: [0.35, 0.35, 0.35]     # light reaching every surface
  lights:                       # directional lights (at most 8); direction points toward the light
    - direction: [-0.4, -0.3, 1.0]    # key light, mostly from above
      rgb: [0.55, 0.55, 0.55]
    - direction: [-1.0, 0.6, 0.3]     # fill light from the side
      rgb: [0.25, 0.25, 0.28]
