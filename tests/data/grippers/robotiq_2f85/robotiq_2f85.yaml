# Hand YAML for the Robotiq 2F-85 adaptive gripper as its public ROS description publishes it:
# robotiq_arg85_description/ is github.com/a-price/robotiq_arg85_description at commit a65190b
# (2020-05-19), copied unchanged (licence: BSD, declared in its package.xml). Only this file is
# ours (docs/hand.md, "Bringing in a public gripper"). Run it with
#   grasp trial --hand tests/data/grippers/robotiq_2f85/robotiq_2f85.yaml \
#               --package-path tests/data/grippers/robotiq_2f85 --object 003_cracker_box
#
# What the loader does with the URDF as published (it prints these as notes):
# - the SolidWorks exporter's full inertia tensors are diagonalised into principal axes;
# - the outer fingers hang on fixed joints: each is merged into its knuckle;
# - the description is one degree of freedom: finger_joint drives five <mimic> followers, the
#   parallel four-bar linkages of both fingers. Three of them (multiplier -1) are driven to
#   negative angles outside their own <limit> [0, 0.8757]: as in ROS, those limits are not
#   enforced; finger_joint's [0, 0.725] bounds the whole linkage;
# - the URDF's effort="1000" does not drive the linkage: the force model below does.
# The published description has no spring or second degree of freedom per finger, so the fingers
# close as a rigid parallel linkage (the fingertips stay parallel), not as the real gripper's
# underactuated fingers that wrap once the proximal phalanx is blocked.
# Units: SI (m, s, rad, N). Frames: H = the URDF's root link (robotiq_85_base_link): z_H the
# approach axis, x_H the closing axis, the left finger (pad_0) at +x.
urdf: robotiq_arg85_description/robots/robotiq_arg85_description.URDF

actuator:
  joint: finger_joint             # the published leader of every <mimic>
  closing_speed_rad_s: 0.6        # knuckle speed while closing [rad/s]: fingertips at about
                                  # 34 mm/s (the 2F-85 moves at 20-150 mm/s)
  opening_speed_rad_s: 1.5        # speed limit while opening to a preshape [rad/s]
  force_limit_n: 40.0             # pad force per finger at stall [N] (the 2F-85 grips with
                                  # 20-235 N)
  lever_arm_m: 0.075              # knuckle axis to the fingertip pad's centre [m]: 57 mm of
                                  # knuckle and 18 mm up the fingertip
  stall_speed_rad_s: 0.02         # below this |actuator speed| the fingers count as stalled
  stall_time_s: 0.08              # ... for this long [s]
  position_gain: 0.3              # fraction of the position error corrected per step in preshape
                                  # moves [-]
  open_position_rad: 0.0          # fully open: the fingertip pads 78 mm apart
  closed_position_rad: 0.725      # finger_joint's upper limit in the URDF

skin:                             # the fingertips' rubber pads (as the project's hand)
  contact_stiffness_n_m: 10000.0
  contact_damping_n_s_m: 40.0
  patch_semi_axes_m: [0.005, 0.005]

# The fingertip's flat inner face: x = -7.8 mm in the inner finger's frame, 22 mm wide (y) and
# 37 mm long (z from 7 to 44 mm); the collider's 1 mm margin stands outside it. 6 x 10 taxels at
# 3.4 mm (20.4 x 34 mm) cover it.
pads:
  - name: pad_0                   # left fingertip (+x side)
    link: left_inner_finger
    rows: 6
    cols: 10
    layer_thickness_m: 0.0        # the collider is the skin
    skin_depth_m: 0.006
    origin_xyz: [-0.0088, 0.0, 0.0255]
    origin_rpy: [0.0, -1.5707963267948966, 0.0]  # z_P = -x_L into the grasp, x_P toward the tip
  - name: pad_1                   # right fingertip (-x side); its frame is the left one's turned
    link: right_inner_finger      # half a turn about z, so the same mount
    rows: 6
    cols: 10
    layer_thickness_m: 0.0
    skin_depth_m: 0.006
    origin_xyz: [-0.0088, 0.0, 0.0255]
    origin_rpy: [0.0, -1.5707963267948966, 0.0]

link_friction: 1.0
