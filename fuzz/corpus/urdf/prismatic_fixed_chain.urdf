<robot name="chain">
  <link name="base"><inertial><mass value="5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="a"/>
  <link name="LF_FOOT"><inertial><origin xyz="0 0 -0.1"/><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="fix" type="fixed"><parent link="base"/><child link="a"/><origin xyz="0 0 -0.1" rpy="0 0.5 0"/></joint>
  <joint name="LF_HAA" type="prismatic"><parent link="a"/><child link="LF_FOOT"/><axis xyz="0 0 2"/><limit lower="-0.2" upper="0.2"/></joint>
</robot>
