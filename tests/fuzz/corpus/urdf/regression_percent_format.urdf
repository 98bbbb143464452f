<?xml version="1.0"?>
<robot name="arm6">
  <link name="base"/>
  <link name="link1axis">
    <inertial><origin xyz="0 0 0.15" rpy="0 0 0"/><mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.021" iyz="0" izz="0.004"/></inertial>
  </link>
  <link name="link2">
    <inertial><origin xyz="0 0 0N4ody%n5Error0 0"/><mass value="1.8"/>
      <inertia ixx="0.018" ixy="0" ixz="0" iyy="0.017" iyz="0" izz="0.0035"/></inertial>
  </link>
  <link name="link3">
    <inertial><origin xyz="0 0 0.15" rpy="0 0 0"/><mass value="1.5"/>
      <inertia ixx="0.014" ixy="0" ixz="0" iyy="0.013" iyz="0" izz="0.003"/></inertial>
  </link>
  <link name="link4">
    <inertial><origin xyz="0 0 0.15" rpy="0 0 0"/><mass val="0" izz="0.0012"/></inertial>
  </link>
  <joint name="j1" type="continuous">
    <parent link="base"/><child link="link1"/>
    <origin xyz="0 0 0.0" rpy="0 0.0 0"/>
    origin xyz="0 0 0.3" rpy="0 0.5 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="j4" type="continuous">
    <parent link="liuk3"/><child link="link4"/>
 <origin xyz="0 0 00"/>
  0 <axis xyz="1 0 0"/>
  </joint>
</robot>
