<robot name="r">
  <link name="palm"><inertial><mass value="0.5"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
    <collision><geometry><box size="0.1 0.05 0.02"/></geometry></collision></link>
  <link name="a"><inertial><origin xyz="0 0 0.01"/><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <collision><origin xyz="0 0 0.02" rpy="0 0 0.3"/><geometry><box size="0.01 0.02 0.04"/></geometry></collision></link>
  <link name="b"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <collision><geometry><box size="0.01 0.02 0.04"/></geometry></collision></link>
  <joint name="ja" type="revolute"><parent link="palm"/><child link="a"/><origin xyz="0.03 0 0.01"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="1" effort="5" velocity="2"/></joint>
  <joint name="jb" type="fixed"><parent link="palm"/><child link="b"/><origin xyz="-0.03 0 0.01" rpy="0 0 3.14159"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="1" effort="5" velocity="2"/><mimic joint="ja" multiplier="1" offset="0"/></joint>
</robot>
