<?xml version="1.0"?>
<!-- two_finger_adaptive: an underactuated two-finger adaptive gripper of the Robotiq-2F-140
     class, written for this project (docs/hand.md). Hand frame H = the palm link frame: origin at
     the palm centre, z_H = approach axis (toward the object), x_H = closing axis (finger 0 at +x),
     y_H = z_H x x_H. Each finger: a proximal and a distal phalanx on revolute joints about -y_H
     (finger 0) / +y_H (finger 1), so a positive angle always closes. What URDF cannot say (one
     actuator for both fingers, the pre-loaded torsion spring that keeps each distal phalanx
     parallel in free air, the stop at parallel, the soft skin) is in two_finger_adaptive.yaml.
     The distal limits are wide: the curl theta = q_proximal + q_distal is held in [0, max_curl]
     by the hand YAML's finger mechanism. Collision geometry is boxes only; the distal boxes stand
     3 mm proud of the proximal ones on the inner side so that a pinch touches the distal pads.
     The phalanges are 20.4 mm wide (y_H), the width of their 6-row tactile pads (6 x 3.4 mm), so
     the pads cover the inner faces across their whole width (docs/tactile.md, "Pad coverage").
     Units: m, kg, kg m^2, rad, N m, rad/s. -->
<robot name="two_finger_adaptive">
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="3.050000e-04" ixy="0" ixz="0" iyy="2.125000e-03" iyz="0" izz="2.180000e-03"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.06 0.05"/></geometry>
    </collision>
  </link>
  <link name="finger_0_proximal">
    <inertial>
      <origin xyz="0.004 0 0.04" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4.544107e-05" ixy="0" ixz="0" iyy="4.437333e-05" iyz="0" izz="4.481067e-06"/>
    </inertial>
    <collision>
      <origin xyz="0.004 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.016 0.0204 0.08"/></geometry>
    </collision>
  </link>
  <link name="finger_0_distal">
    <inertial>
      <origin xyz="-0.001 0 0.03" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="2.008080e-05" ixy="0" ixz="0" iyy="1.872000e-05" iyz="0" izz="2.800800e-06"/>
    </inertial>
    <collision>
      <origin xyz="-0.001 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.012 0.0204 0.06"/></geometry>
    </collision>
  </link>
  <link name="finger_1_proximal">
    <inertial>
      <origin xyz="-0.004 0 0.04" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4.544107e-05" ixy="0" ixz="0" iyy="4.437333e-05" iyz="0" izz="4.481067e-06"/>
    </inertial>
    <collision>
      <origin xyz="-0.004 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.016 0.0204 0.08"/></geometry>
    </collision>
  </link>
  <link name="finger_1_distal">
    <inertial>
      <origin xyz="0.001 0 0.03" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="2.008080e-05" ixy="0" ixz="0" iyy="1.872000e-05" iyz="0" izz="2.800800e-06"/>
    </inertial>
    <collision>
      <origin xyz="0.001 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.012 0.0204 0.06"/></geometry>
    </collision>
  </link>
  <joint name="finger_0_proximal_joint" type="revolute">
    <parent link="palm"/>
    <child link="finger_0_proximal"/>
    <origin xyz="0.08 0 0.025" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="1.0" effort="10.0" velocity="2.0"/>
  </joint>
  <joint name="finger_0_distal_joint" type="revolute">
    <parent link="finger_0_proximal"/>
    <child link="finger_0_distal"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.05" upper="1.45" effort="20.0" velocity="4.0"/>
  </joint>
  <joint name="finger_1_proximal_joint" type="revolute">
    <parent link="palm"/>
    <child link="finger_1_proximal"/>
    <origin xyz="-0.08 0 0.025" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="1.0" effort="10.0" velocity="2.0"/>
  </joint>
  <joint name="finger_1_distal_joint" type="revolute">
    <parent link="finger_1_proximal"/>
    <child link="finger_1_distal"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.05" upper="1.45" effort="20.0" velocity="4.0"/>
  </joint>
</robot>
