<?xml version="1.0"?>
<!-- arm3: a small three-joint spatial arm of our own design (not a benchmark task).
     base_link (fixed to the world) -> link1 (shoulder_yaw, z) -> link2 (shoulder_pitch, y)
     -> link3 (elbow, y). At zero joint angles the arm points straight up.
     Inertias are those of the solid collision shapes (cylinders / box) about their centres. -->
<robot name="arm3">
  <!-- MuJoCo compiler extension: drop <visual> geoms (collision shapes become the geoms),
       keep the fixed base_link as its own body, fix slightly inconsistent inertias if any. -->
  <mujoco>
    <compiler discardvisual="true" fusestatic="false" balanceinertia="true"/>
  </mujoco>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="1.0"/>
      <!-- cylinder r 0.06, h 0.05 -->
      <inertia ixx="0.00110833333" ixy="0" ixz="0" iyy="0.00110833333" iyz="0" izz="0.0018"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.05"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.05"/></geometry>
    </collision>
  </link>

  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.8"/>
      <!-- cylinder r 0.04, h 0.10 -->
      <inertia ixx="0.000986666667" ixy="0" ixz="0" iyy="0.000986666667" iyz="0" izz="0.00064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.10"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.10"/></geometry>
    </collision>
  </link>

  <link name="link2">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="0.6"/>
      <!-- cylinder r 0.03, h 0.30 -->
      <inertia ixx="0.004635" ixy="0" ixz="0" iyy="0.004635" iyz="0" izz="0.00027"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.30"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.30"/></geometry>
    </collision>
  </link>

  <link name="link3">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="0.3"/>
      <!-- box 0.04 x 0.04 x 0.25 -->
      <inertia ixx="0.0016025" ixy="0" ixz="0" iyy="0.0016025" iyz="0" izz="0.00008"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><box size="0.04 0.04 0.25"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><box size="0.04 0.04 0.25"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_yaw" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="10" velocity="2.0"/>
    <dynamics damping="0.1"/>
  </joint>

  <joint name="shoulder_pitch" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="8" velocity="2.0"/>
    <dynamics damping="0.1"/>
  </joint>

  <joint name="elbow" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0.30" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="2.4" effort="5" velocity="3.0"/>
    <dynamics damping="0.05"/>
  </joint>
</robot>
