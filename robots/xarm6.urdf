<?xml version="1.0"?>
<!-- UFactory xArm6, kinematic chain from /work/shared/docs/xarm6.md (UFactory's published
     joint origins, axes and limits). No meshes: each link carries one collision cylinder
     and a rough inertial so dynamics-aware tools accept the file. Units: m, rad, N m, rad/s.
     Cross-check: all joints at 0 puts link6's origin at (0.207, 0, 0.112) in link_base. -->
<robot name="xarm6">
  <link name="link_base">
    <inertial><origin xyz="0 0 0.06" rpy="0 0 0"/><mass value="2.7"/>
      <inertia ixx="0.0054" ixy="0" ixz="0" iyy="0.0054" iyz="0" izz="0.0027"/></inertial>
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision>
  </link>
  <link name="link1">
    <inertial><origin xyz="0 0 -0.05" rpy="0 0 0"/><mass value="2.4"/>
      <inertia ixx="0.0048" ixy="0" ixz="0" iyy="0.0048" iyz="0" izz="0.0024"/></inertial>
    <collision><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.12"/></geometry></collision>
  </link>
  <link name="link2">
    <inertial><origin xyz="0.027 -0.142 0" rpy="0 0 0"/><mass value="2.5"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.0025"/></inertial>
    <collision><origin xyz="0.027 -0.142 0" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.12"/></geometry></collision>
  </link>
  <link name="link3">
    <inertial><origin xyz="0.04 0.15 0" rpy="0 0 0"/><mass value="1.5"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.0015"/></inertial>
    <collision><origin xyz="0.04 0.15 0" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.1"/></geometry></collision>
  </link>
  <link name="link4">
    <inertial><origin xyz="0 0 -0.05" rpy="0 0 0"/><mass value="1.3"/>
      <inertia ixx="0.0026" ixy="0" ixz="0" iyy="0.0026" iyz="0" izz="0.0013"/></inertial>
    <collision><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.1"/></geometry></collision>
  </link>
  <link name="link5">
    <inertial><origin xyz="0.038 0.05 0" rpy="0 0 0"/><mass value="1.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/></inertial>
    <collision><origin xyz="0.038 0.05 0" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.08"/></geometry></collision>
  </link>
  <link name="link6">
    <inertial><origin xyz="0 0 -0.015" rpy="0 0 0"/><mass value="0.2"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0002"/></inertial>
    <collision><origin xyz="0 0 -0.015" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.03"/></geometry></collision>
  </link>
  <link name="link_eef"/>
  <joint name="joint1" type="revolute">
    <parent link="link_base"/><child link="link1"/>
    <origin xyz="0 0 0.267" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28319" upper="6.28319" effort="50" velocity="3.14"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.05900" upper="2.09440" effort="50" velocity="3.14"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0.0535 -0.2845 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.92700" upper="0.19198" effort="32" velocity="3.14"/>
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="0.0775 0.3425 0" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28319" upper="6.28319" effort="32" velocity="3.14"/>
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="link4"/><child link="link5"/>
    <origin xyz="0 0 0" rpy="1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.69297" upper="3.14159" effort="32" velocity="3.14"/>
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="link5"/><child link="link6"/>
    <origin xyz="0.076 0.097 0" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28319" upper="6.28319" effort="20" velocity="3.14"/>
  </joint>
  <!-- Tool frame at link6's flange; a gripper TCP offset goes in the robot config. -->
  <joint name="joint_eef" type="fixed">
    <parent link="link6"/><child link="link_eef"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
