<?xml version="1.0"?>
<!-- A parallel gripper tool of the simulated B-LEARN cell (cellsup). Frame:
     +x is the tool's front, +y its left, -z its bottom (paper Fig. 18).
     The palm hangs below the coupling plate; two fingers slide along y; the
     pneumatic tubes stick out at the back. -->
<robot name="gripper">
  <link name="palm">
    <inertial><origin xyz="0 0 -0.03"/><mass value="1.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><origin xyz="0 0 -0.03"/><geometry><box size="0.06 0.10 0.06"/></geometry><material name="blue"><color rgba="0.2 0.35 0.8 1"/></material></visual>
    <collision><origin xyz="0 0 -0.03"/><geometry><box size="0.06 0.10 0.06"/></geometry></collision>
  </link>
  <link name="tubes">
    <inertial><origin xyz="-0.045 0 -0.02"/><mass value="0.05"/><inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
    <visual><origin xyz="-0.045 0 -0.02"/><geometry><box size="0.03 0.03 0.02"/></geometry><material name="yellow"><color rgba="0.9 0.85 0.1 1"/></material></visual>
    <collision><origin xyz="-0.045 0 -0.02"/><geometry><box size="0.03 0.03 0.02"/></geometry></collision>
  </link>
  <joint name="tubes_mount" type="fixed"><parent link="palm"/><child link="tubes"/><origin xyz="0 0 0"/></joint>
  <link name="left_finger">
    <inertial><origin xyz="0 0 -0.035"/><mass value="0.05"/><inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
    <visual><origin xyz="0 0 -0.035"/><geometry><box size="0.03 0.01 0.07"/></geometry><material name="grey"><color rgba="0.6 0.6 0.6 1"/></material></visual>
    <collision><origin xyz="0 0 -0.035"/><geometry><box size="0.03 0.01 0.07"/></geometry></collision>
  </link>
  <joint name="left_finger" type="prismatic">
    <parent link="palm"/><child link="left_finger"/>
    <origin xyz="0 0.0 -0.06"/><axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.045" effort="80" velocity="0.2"/>
  </joint>
  <link name="right_finger">
    <inertial><origin xyz="0 0 -0.035"/><mass value="0.05"/><inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
    <visual><origin xyz="0 0 -0.035"/><geometry><box size="0.03 0.01 0.07"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 -0.035"/><geometry><box size="0.03 0.01 0.07"/></geometry></collision>
  </link>
  <joint name="right_finger" type="prismatic">
    <parent link="palm"/><child link="right_finger"/>
    <origin xyz="0 0.0 -0.06"/><axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.045" effort="80" velocity="0.2"/>
  </joint>
</robot>
