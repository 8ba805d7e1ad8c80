# Hand YAML for the Franka Emika hand, a parallel-jaw gripper with two prismatic fingers, as
# Drake's model repository publishes it: franka_description/ holds urdf/panda_hand.urdf and
# LICENSE.TXT of github.com/RobotLocomotion/models at commit 289f36c (Apache 2.0, from Franka's
# franka_ros), copied unchanged. Its visual meshes (package://drake_models/...) are not read: the
# simulator draws the collision geometry. Only this file is ours (docs/hand.md, "Bringing in a
# public gripper"). Run it with
#   grasp trial --hand tests/data/grippers/franka_hand/franka_hand.yaml --object 003_cracker_box
#
# What the URDF does not say and this file does:
# - its root link's frame has the fingers sliding along y: palm_frame turns H a quarter turn
#   about z, so that x_H is the closing axis (the left finger, pad_0, at +x_H);
# - it drives each finger by its own transmission; the hand has one motor moving both fingers
#   symmetrically, so the left finger's joint follows the right one's (couplings);
# - the frame panda_finger_tip_center, on a fixed joint and without mass, is merged into the palm.
# Units: SI (m, s, N); the driven joint is prismatic, so the actuator's positions are in m.
urdf: franka_description/urdf/panda_hand.urdf

palm_frame:                       # H in the URDF root link's frame
  origin_xyz: [0.0, 0.0, 0.0]
  origin_rpy: [0.0, 0.0, 1.5707963267948966]

couplings:                        # <mimic> relations the URDF does not write
  - joint: panda_finger_joint2    # the left finger, q in [0, 0.045] (open at 0.045)
    leader: panda_finger_joint1   # the right finger, q in [-0.045, 0] (open at -0.045)
    multiplier: -1.0

actuator:
  joint: panda_finger_joint1
  closing_speed_m_s: 0.05         # finger speed while closing [m/s] (the hand: up to 0.05 each)
  opening_speed_m_s: 0.1          # speed limit while opening to a preshape [m/s]
  force_limit_n: 10.0             # pad force per finger at stall [N]: the motor's force on the
                                  # driven joint is 2 x 10 N, the URDF's effort="20"
  stall_speed_m_s: 0.002          # below this |finger speed| the fingers count as stalled [m/s]
  stall_time_s: 0.08              # ... for this long [s]
  position_gain: 0.3              # fraction of the position error corrected per step in preshape
                                  # moves [-]
  open_position_m: -0.045         # fully open: the fingertips 90 mm apart
  closed_position_m: 0.0          # closed: the fingertips touch

skin:                             # the fingertips' rubber pads (as the project's hand)
  contact_stiffness_n_m: 10000.0
  contact_damping_n_s_m: 40.0
  patch_semi_axes_m: [0.005, 0.005]

# The fingertip's contact face: four 1 mm spheres at x = +-5 mm, z = 40 and 50 mm in the finger's
# frame, their surface 0.5 mm inside the finger's centre plane, over a 9 mm sphere; 4 x 6 taxels
# at 3.4 mm (13.6 x 20.4 mm) centred on it.
pads:
  - name: pad_0                   # left finger (+x_H side), facing -y of its frame
    link: panda_leftfinger
    rows: 4
    cols: 6
    layer_thickness_m: 0.0        # the collider is the skin
    skin_depth_m: 0.006
    origin_xyz: [0.0, -0.0005, 0.045]
    origin_rpy: [0.0, -1.5707963267948966, 1.5707963267948966]  # z_P = -y_L, x_P = z_L
  - name: pad_1                   # right finger (-x_H side), facing +y of its frame
    link: panda_rightfinger
    rows: 4
    cols: 6
    layer_thickness_m: 0.0
    skin_depth_m: 0.006
    origin_xyz: [0.0, 0.0005, 0.045]
    origin_rpy: [0.0, -1.5707963267948966, -1.5707963267948966]  # z_P = +y_L, x_P = z_L

link_friction: 1.0
