<?xml version="1.0"?>
<!-- Test fixture written for fuzzymap (issue 14: "adding a new arm is a URDF and an experiment
     file"): a 3-joint elbow arm, base yaw about z, shoulder and elbow pitch about y, links of
     0.35 m and 0.30 m, a fixed tool 0.05 m beyond the wrist. Made-up masses and inertias. -->
<robot name="elbow3">
  <link name="base"/>
  <link name="turret">
    <inertial><origin xyz="0 0 0.05"/><mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.008"/></inertial>
  </link>
  <link name="upper">
    <inertial><origin xyz="0.175 0 0"/><mass value="1.5"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.016" iyz="0" izz="0.016"/></inertial>
  </link>
  <link name="fore">
    <inertial><origin xyz="0.15 0 0"/><mass value="1.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.008"/></inertial>
  </link>
  <link name="tool"/>
  <joint name="yaw" type="revolute"><parent link="base"/><child link="turret"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="50" velocity="3"/></joint>
  <joint name="shoulder" type="revolute"><parent link="turret"/><child link="upper"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="50" velocity="3"/></joint>
  <joint name="elbow" type="continuous"><parent link="upper"/><child link="fore"/>
    <origin xyz="0.35 0 0"/><axis xyz="0 1 0"/></joint>
  <joint name="tool_fixed" type="fixed"><parent link="fore"/><child link="tool"/>
    <origin xyz="0.35 0 0"/></joint>
</robot>
