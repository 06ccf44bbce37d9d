<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE robot>
<!-- a comment with <tags> -->
<robot name="tiny" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1e1"/>
    <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <visual><geometry><box size="1 1 1"/></geometry><![CDATA[ <not a tag> ]]></visual></link>
  <link name='LF_FOOT'><inertial><mass value="0.1"/><inertia ixx="1e-3" iyy="1e-3" izz="1e-3" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="LF_HAA" type="continuous"><parent link="base"/><child link="LF_FOOT"/>
    <origin xyz="0.3 0.2 -0.4" rpy="&#x30; 1.5707963 &#48;"/><axis xyz="0 0 1"/><mimic joint="x"/></joint>
  <?processing instruction?>
</robot>
