<?xml version="1.0"?>
<robot name="m">
  <link name="base"/>
  <link name="l1"/>
  <joint name="j" type="continuous"><parent link="base"/><child link="l1"/></joint>
</robot>
