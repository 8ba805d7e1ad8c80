# Hand-level description of assets/hands/two_finger_parallel.urdf: the earlier hand, whose fingers are rigid parallel linkages (<mimic>); kept as the mimic example and the physics benchmark's reference (docs/hand.md).
# Units: SI (m, s, rad, N). Frames: H = palm link frame (see the URDF header comment).
urdf: two_finger_parallel.urdf   # relative to this file

actuator:
  joint: finger_0_proximal_joint  # the one driven joint; every other joint follows by <mimic>
  closing_speed_rad_s: 0.6        # commanded proximal joint speed while closing [rad/s]
  opening_speed_rad_s: 1.5        # speed limit while opening to a preshape [rad/s]
  force_limit_n: 40.0             # nominal normal force per pad at stall [N]: the motor torque
                                  # limit is 2 * force_limit_n * lever_arm_m (two fingers share it)
  lever_arm_m: 0.11               # proximal joint axis to pad centre, fingers straight [m]
  stall_speed_rad_s: 0.02         # below this |actuator speed| the fingers count as stalled [rad/s]
  stall_time_s: 0.08              # ... for this long [s]
  position_gain: 0.3              # Bullet motor position gain (ERP-like, 0..1) for preshape moves
  open_position_rad: 0.0          # actuator position of the fully open hand (pads 146 mm apart)
  closed_position_rad: 1.0        # actuator position at the closing limit [rad]

pads:
  - name: pad_0            # pad of finger 0 (+x side)
    link: finger_0_distal
    origin_xyz: [-0.007, 0.0, 0.03]   # pad frame P in the link frame: centre of the sensing surface [m]
    origin_rpy: [0.0, -1.5707963267948966, 0.0]  # z_P = outward normal into the grasp, x_P along the finger toward the tip
  - name: pad_1            # pad of finger 1 (-x side)
    link: finger_1_distal
    origin_xyz: [0.007, 0.0, 0.03]
    origin_rpy: [0.0, -1.5707963267948966, 3.141592653589793]

link_friction: 1.0         # Coulomb friction coefficient of the hand's links (Bullet multiplies it
                           # with the object's coefficient)
