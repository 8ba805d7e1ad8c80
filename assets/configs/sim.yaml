# Physics and grasp-executor parameters (docs/hand.md, docs/protocol.md). SI units throughout.
physics:
  time_step_s: 0.0020833333333333333  # fixed step, 480 Hz [s] (sweep and reason in docs/hand.md)
  solver_iterations: 60               # sequential-impulse iterations per step [-] (chosen on
                                      # training objects: docs/performance.md)
  articulated_warmstarting: 1.0       # share of the last step's impulse the fingers' contact
                                      # rows start from (Bullet's articulated warm starting; 0 off)
  gravity_m_s2: -9.81                 # along z_W [m/s^2]
  erp: 0.2                            # contact/joint error reduction per step [-]
  mimic_erp: 2.0                      # position feedback gain of the <mimic> gear constraints [-]:
                                      # the gear row corrects mimic_erp * erp of its angle error per
                                      # step; 1.0 left 0.8 deg under a 40 N grip, 2.0 leaves 0.4 deg
  table_half_extents_m: [0.5, 0.5, 0.05]  # static table box; its top face is z_W = 0 [m]
  table_friction: 0.8                 # table Coulomb friction coefficient [-]
  table_spinning_friction_m: 0.001    # torsional friction length of table contacts [m]: spin
                                      # moment <= this x mu N (a ~2 mm rigid contact patch)
  object_rolling_friction_m: 0.0001   # rolling resistance length of every object [m]; Bullet
                                      # solves rigid-rigid spinning friction only when it is > 0
                                      # (on the table; the skin's contacts drop it, docs/hand.md)
  fault_max_speed_m_s: 20.0           # an object or hand faster than this is a simulation fault [m/s]
  fault_min_z_m: -0.02                # an object centre below this z_W fell through the table [m]

executor:
  pregrasp_distance_m: 0.08     # pre-grasp pose = grasp pose backed off along -z_H by this [m]
  approach_speed_m_s: 0.10      # hand speed while approaching along z_H [m/s]
  hand_max_force_n: 2000.0      # force bound of the constraint that moves the hand [N]
  preshape_time_s: 0.6          # time given to open the fingers to the preshape [s]
  close_timeout_s: 3.0          # closing stops here if the fingers never stall [s]
  settle_time_s: 0.3            # hold still after the stall before the reading [s]
  lift_height_m: 0.15           # lift along +z_W [m]
  lift_speed_m_s: 0.10          # [m/s]
  hold_time_s: 2.0              # hold the lifted object still [s]
  hold_rest_window_s: 0.1        # the hold ends once the object has been at rest (both speeds
                                # below) this long; 0: the whole hold (docs/protocol.md; chosen
                                # on training objects, docs/performance.md) [s]
  hold_rest_speed_m_s: 0.001    # at rest: the object's centre of mass slower than this [m/s]
  hold_rest_angular_speed_rad_s: 0.01  # ... and the object turning slower than this [rad/s]
  shake_amplitude_m: 0.02       # shake: sinusoidal hand translation along x_W then y_W [m]
  shake_frequency_hz: 2.0       # [Hz] (peak acceleration 4 pi^2 f^2 A = 3.2 m/s^2)
  shake_cycles: 1               # full periods per axis [-]
  post_shake_time_s: 0.3        # still time after the shake before the decision [s]
  success_max_displacement_m: 0.02  # stable if the object moved less than this relative to H [m]
  contact_distance_m: 0.002     # a manifold point closer than this counts as contact [m]
  adapt_speed_m_s: 0.05         # hand speed while executing an adaption translation [m/s]
