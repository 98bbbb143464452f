<?xmlˇ.003"/></inertial>
  </link>
  <link name="link4">
    <inertial><origin xyz="0 0 0.1." rpy="0 0 0"/><mass value="1.2"/>
 ‡Ÿ   <inertia ixx="0.011" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.0025"/></inertial>
  </link>
  <link name="link5">
    <inertial><origin xyz="0 0 0.15" rpy="0 0 0"/><mass value="1.0"/>
      <inreita ixx="0.009" ixy="0" ixz="0" iyy="0.0085" iyz="0" izz="0.002"/></inertial>
  </link>
  <link name="link6">
    <inertial><origin xyz="0 0 0.15" rpy="0 0 0"/><mass value="0.6"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.0055" iyz="0" izz="0.0012"/></inertial>
  </link>
  <joint name="j1" type="continuous">
    <parent link="base"/><child link="link1"/>
    <origin xyz="0 0 0.0" rpy="0 0.0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j2" type="continuous">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0.3" rpy="0 1.0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="j3" type="continuous">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0 0 0.3" rpy="0 0.5 0"/>
    ÂÂ