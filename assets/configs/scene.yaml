# One trial's scene (read by grasp::sim::SceneAssets::Load; docs/protocol.md, "The scene").
# World frame W: z up, the table top is the plane z = 0, its centre the origin. SI units except
# where a field's name says deg. Every field is required; unknown fields are errors.

# Where the object is put on the table. Drawn from the trial's placement stream
# Rng(DeriveSeed(seed, "placement", 0)) in the order x, y, yaw. The object keeps the orientation
# of its model (for YCB: the scan frame, z up, so it stands upright) turned by the yaw about z_W.
placement:
  x_range_m: 0.03        # object centre x uniform in [-x_range_m, +x_range_m] [m]
  y_range_m: 0.03        # object centre y uniform in [-y_range_m, +y_range_m] [m]
  yaw_range_deg: 180.0   # yaw about z_W uniform in [-yaw_range_deg, +yaw_range_deg] [deg], <= 180
  drop_height_m: 0.002   # gap between the object's lowest point and the table before the drop [m]
  settle_time_s: 0.5     # simulated time the object is left to settle before anything else
                         # happens, at least [s]
  max_settle_time_s: 3.0 # ... then longer, up to this in all, until it has been at rest for
                         # rest_window_s: a bottle that tips over lies down before the camera
                         # looks (022_windex_bottle, seed 0: 64 mm and 0.83 rad from where it
                         # comes to rest after 0.5 s; sim test
                         # GraspScene.ATopplingObjectIsObservedAfterItCameToRest) [s]
  rest_linear_speed_m_s: 0.005    # at rest: centre-of-mass speed below this [m/s]
  rest_angular_speed_rad_s: 0.1   # ... and angular speed below this [rad/s]
  rest_window_s: 0.1              # ... without a break for this long [s]

# The hand's placement error (imperfect hand-eye calibration), drawn per hand placement k from
# Rng(DeriveSeed(seed, "calibration", k)): the commanded pose is the planned pose translated by
# N(0, translation_stddev_m^2) per world axis and rotated about the hand origin by the rotation
# vector N(0, rotation_stddev_deg^2) per world axis. Adaption actions are relative moves of the
# hand and get no extra error.
calibration_error:
  translation_stddev_m: 0.004  # per-axis standard deviation of the position error [m]
  rotation_stddev_deg: 1.15    # per-axis standard deviation of the orientation error [deg]
                               # (0.02 rad)
