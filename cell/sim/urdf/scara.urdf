<?xml version="1.0"?>
<!-- SCARA assembly robot of the simulated B-LEARN cell (cellsup).
     Two revolute arm joints (shoulder, elbow) about the vertical, a vertical
     prismatic quill, a revolute wrist, and a six-axis force/torque sensor as a
     fixed joint between the flange and the tool adapter: tools are attached to
     the adapter, so the sensor sees every load on tool, fingers and part. -->
<robot name="scara">
  <link name="base">
    <inertial><origin xyz="0 0 0.25"/><mass value="0"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual><origin xyz="0 0 0.28"/><geometry><cylinder radius="0.08" length="0.56"/></geometry><material name="grey"><color rgba="0.5 0.5 0.55 1"/></material></visual>
    <collision><origin xyz="0 0 0.28"/><geometry><cylinder radius="0.08" length="0.56"/></geometry></collision>
  </link>
  <link name="upper_arm">
    <inertial><origin xyz="0.175 0 0"/><mass value="8"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <visual><origin xyz="0.175 0 0"/><geometry><box size="0.43 0.12 0.08"/></geometry><material name="orange"><color rgba="0.95 0.55 0.1 1"/></material></visual>
    <collision><origin xyz="0.175 0 0"/><geometry><box size="0.43 0.12 0.08"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper_arm"/>
    <origin xyz="0 0 0.60"/><axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="400" velocity="3"/>
  </joint>
  <link name="forearm">
    <inertial><origin xyz="0.15 0 0"/><mass value="5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/></inertial>
    <visual><origin xyz="0.15 0 0"/><geometry><box size="0.38 0.10 0.07"/></geometry><material name="orange"/></visual>
    <collision><origin xyz="0.15 0 0"/><geometry><box size="0.38 0.10 0.07"/></geometry></collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/><child link="forearm"/>
    <origin xyz="0.35 0 0.08"/><axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="300" velocity="3"/>
  </joint>
  <link name="quill">
    <inertial><origin xyz="0 0 -0.05"/><mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.001"/></inertial>
    <visual><origin xyz="0 0 0.0"/><geometry><cylinder radius="0.015" length="0.40"/></geometry><material name="steel"><color rgba="0.8 0.8 0.85 1"/></material></visual>
  </link>
  <joint name="quill" type="prismatic">
    <parent link="forearm"/><child link="quill"/>
    <origin xyz="0.30 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.40" upper="0.0" effort="3000" velocity="0.5"/>
  </joint>
  <link name="flange">
    <inertial><origin xyz="0 0 0"/><mass value="0.2"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
    <visual><geometry><cylinder radius="0.03" length="0.01"/></geometry><material name="steel"/></visual>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="quill"/><child link="flange"/>
    <origin xyz="0 0 -0.20"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="50" velocity="4"/>
  </joint>
  <link name="tool_adapter">
    <!-- the adapter's inertia stands for the wrist drive's reflected inertia; a
         near-massless wrist would let the attached tool swing it -->
    <inertial><origin xyz="0 0 -0.015"/><mass value="0.3"/><inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.05"/></inertial>
    <visual><origin xyz="0 0 -0.015"/><geometry><cylinder radius="0.035" length="0.03"/></geometry><material name="black"><color rgba="0.1 0.1 0.1 1"/></material></visual>
  </link>
  <joint name="ft_sensor" type="fixed">
    <parent link="flange"/><child link="tool_adapter"/>
    <origin xyz="0 0 -0.005"/>
  </joint>
</robot>
