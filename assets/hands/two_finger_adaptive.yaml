# Hand-level description of assets/hands/two_finger_adaptive.urdf (docs/hand.md): what URDF cannot
# say. Units: SI (m, s, rad, N). Frames: H = palm link frame (see the URDF header comment).
urdf: two_finger_adaptive.urdf   # relative to this file

actuator:                         # one motor drives both fingers' transmissions
  closing_speed_rad_s: 0.6        # commanded speed of the drive coordinate while closing [rad/s]
                                  # (fingertips at about 50 mm/s; a 2F-140 reaches 150 mm/s)
  opening_speed_rad_s: 1.5        # speed limit while opening to a preshape [rad/s]
  force_limit_n: 40.0             # pinch force per finger at stall with straight fingers [N]: the
                                  # motor's torque on each finger's drive coordinate is
                                  # force_limit_n x the proximal length (80 mm, from the URDF); a
                                  # 2F-140 grips with 10-125 N
  stall_speed_rad_s: 0.02         # below this |actuator speed| the fingers count as stalled [rad/s]
  stall_time_s: 0.08              # ... for this long [s]
  position_gain: 0.3              # fraction of the position error corrected per step in preshape
                                  # moves [-]
  open_position_rad: 0.0          # actuator position of the fully open hand (pads 146 mm apart)
  closed_position_rad: 1.0        # actuator position at the closing limit [rad]

fingers:                          # underactuated fingers sharing the actuator (Robotiq 2F kind)
  - proximal_joint: finger_0_proximal_joint
    distal_joint: finger_0_distal_joint
  - proximal_joint: finger_1_proximal_joint
    distal_joint: finger_1_distal_joint

finger_mechanism:                 # the same for every finger (hand_description.h, docs/hand.md)
  transmission_ratio: 0.125       # c: drive coordinate y = q_proximal + c theta, theta the distal
                                  # curl from parallel. A contact on the distal pad more than
                                  # c x 80 mm = 10 mm above the distal joint keeps the pinch; lower
                                  # (or on the proximal phalanx), the distal phalanx curls in
  spring_rate_n_m_per_deg: 0.00068  # torsion spring on theta (Robotiq 2F-140: about 0.00068 N m/deg)
  spring_preload_deg: 90.0        # wind-up of the spring at theta = 0 (2F-140: 90 deg), so the
                                  # spring holds 0.061 N m against the stop at parallel
  max_curl_rad: 1.4               # the distal phalanx's inner stop: theta <= this [rad]

skin:                             # compliant skin of the phalanges (soft finger contact)
  contact_stiffness_n_m: 10000.0  # per contact point [N/m]: a point contact at the 40 N pinch
                                  # sinks 4 mm, a face (4 points) 1 mm
  contact_damping_n_s_m: 40.0     # per contact point [N s/m]
  patch_semi_axes_m: [0.005, 0.005]  # nominal contact patch (a, b) for torsional friction: the
                                  # spin moment is at most mu N 8 sqrt(ab) / 15 = 2.7 mm x mu N

# Each pad: 6 x 14 taxels at 3.4 mm (47.6 x 20.4 mm), 12 bits, noise and deadband as
# tactile_pad_config.h documents. The skin is the collider: the object sinks into it by Bullet's
# contact stiffness, and a taxel's pressure is proportional to the depth it sinks there (a Winkler
# layer of the same stiffness), scaled so that the pad's total is the solver's normal force.
pads:                             # one pad on the inner face of every phalanx; reading order
  - name: pad_0                   # distal pad of finger 0 (+x side), reaching the fingertip
    link: finger_0_distal
    layer_thickness_m: 0.0        # no layer outside the collider: the collider is the skin
    skin_depth_m: 0.006           # deepest penetration read (a point contact at 60 N) [m]
    origin_xyz: [-0.007, 0.0, 0.0362]  # pad frame P in the link frame: centre of the sensing
                                       # surface (60 mm phalanx, 47.6 mm area ending 0.2 mm short
                                       # of the tip) [m]
    origin_rpy: [0.0, -1.5707963267948966, 0.0]  # z_P = outward normal into the grasp, x_P along
                                                 # the finger toward the tip
  - name: pad_1                   # distal pad of finger 1 (-x side)
    link: finger_1_distal
    layer_thickness_m: 0.0
    skin_depth_m: 0.006
    origin_xyz: [0.007, 0.0, 0.0362]
    origin_rpy: [0.0, -1.5707963267948966, 3.141592653589793]
  - name: pad_2                   # proximal pad of finger 0, centred on the 80 mm phalanx
    link: finger_0_proximal
    layer_thickness_m: 0.0
    skin_depth_m: 0.006
    origin_xyz: [-0.004, 0.0, 0.04]
    origin_rpy: [0.0, -1.5707963267948966, 0.0]
  - name: pad_3                   # proximal pad of finger 1
    link: finger_1_proximal
    layer_thickness_m: 0.0
    skin_depth_m: 0.006
    origin_xyz: [0.004, 0.0, 0.04]
    origin_rpy: [0.0, -1.5707963267948966, 3.141592653589793]

link_friction: 1.0         # Coulomb friction coefficient of the hand's links (Bullet multiplies it
                           # with the object's coefficient)
