<?xml version="1.0"?>
<!-- A test robot with what real descriptions have: package:// STL meshes (test/urdf/meshes, made by
     make_meshes.py), a fixed joint (wrist_mount), a joint without an effort limit (elbow, continuous,
     no <limit>), a mimic joint (finger_right follows finger_left). It hangs from its base under
     gravity; the simulator's default_effort gives the elbow its torque limit. -->
<robot name="gripper_arm">
  <link name="base"/>

  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper_arm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="8" velocity="5"/>
    <dynamics damping="0.05"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0 0 -0.15"/>
      <mass value="1.0"/>
      <inertia ixx="0.0077" iyy="0.0077" izz="0.0004" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.15"/>
      <geometry><mesh filename="package://gail_vr/test/urdf/meshes/upper_arm.stl"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15"/>
      <geometry><mesh filename="package://gail_vr/test/urdf/meshes/upper_arm.stl"/></geometry>
    </collision>
  </link>

  <joint name="elbow" type="continuous">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 -0.3"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.05"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 -0.125"/>
      <mass value="0.6"/>
      <inertia ixx="0.0032" iyy="0.0032" izz="0.0002" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.125"/>
      <geometry><mesh filename="package://gail_vr/test/urdf/meshes/forearm.stl"/></geometry>
    </collision>
  </link>

  <joint name="wrist_mount" type="fixed">
    <parent link="forearm"/>
    <child link="hand"/>
    <origin xyz="0 0 -0.25"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0 0 -0.02"/>
      <mass value="0.2"/>
      <inertia ixx="0.0001" iyy="0.0001" izz="0.0001" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.02"/>
      <geometry><box size="0.1 0.04 0.04"/></geometry>
    </collision>
  </link>

  <joint name="finger_left" type="prismatic">
    <parent link="hand"/>
    <child link="finger_l"/>
    <origin xyz="0.03 0 -0.06"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="5" velocity="0.5"/>
    <dynamics damping="1"/>
  </joint>
  <link name="finger_l">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.01 0.02 0.04"/></geometry></collision>
  </link>

  <joint name="finger_right" type="prismatic">
    <parent link="hand"/>
    <child link="finger_r"/>
    <origin xyz="-0.03 0 -0.06"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.04" effort="5" velocity="0.5"/>
    <mimic joint="finger_left" multiplier="1" offset="0"/>
  </joint>
  <link name="finger_r">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.01 0.02 0.04"/></geometry></collision>
  </link>
</robot>
