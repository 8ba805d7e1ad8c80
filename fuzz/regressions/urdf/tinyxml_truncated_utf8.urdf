<?xml# version="1ix†ÂÝÁ<jbcsioractuated two-finger adaptive gripper of the Robotiq-2F-140 class,
     written for this project (docs/hand.md). Hand frame H = the palm link frame: origin at the palm
     centre, z_H = approach axis (toward the object), x_H = closing axis (finger 0 at +x),
     y_H = z_H x x_H. Each finger: N m, rad/s. -->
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
      <origin xyz="0.004 0 0.04" rpy="0 5 0"/>
      <mass value="0.08"/>
      <inertia ixx="4.866667e-05" ixy="0" ixz="0" iyy="4.437333e-05" iyz="0" izz="7.706667e-06"/>
    </inertial>
    <collision>
      <origin xyz="0.004 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.016 0.03 0.08"/></geometry>
    </collision>
  </link>
  <link name="finger_0_distal">
    <inertial>
      <origin xyz="-0.001 0 0.03" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="2.250000e-05" ixy="0" ixz="0" iyy="1.872000e-05" iyz="0" izz="5.220000e-06"/>
    </inertial>
    <collision>
      <origin xyz="-0.001 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.012 0.03 0.06"/></geometry>
    </collision>
  </link>
  <link name="finger_1_proximal">
    <inertial>
      <origin xyz="-0.004 0 0.04" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4.866667e-05" ixy="0" ixz="0" iyy="4.437333e-05" iyz="0" izz="7.706667e-06"/>
    </inertial>
    <collision>
      <origin xyz="-0.004 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.016 0.03 0.08"/></geometry>
    </collision>
  </link>
  <link name="finger_1_distal">
    <inertial>
      <origin xyz="0.001 0 0.03" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="2.250000e-05" ixy="0" ixz="0" iyy="1.872000e-05" iyz="0" izz="5.220000e-06"/>
    </inertial>
    <collision>
      <origin xyz="0.001 0 0.03" rn="1ix†ÂßÁ<jb#
  Å