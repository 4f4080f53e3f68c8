<?xml version="1.0"?>
<!-- RealMan RM75-B with a generic two-finger parallel gripper, authored for genvid2robot from
     the published joint table and mass properties (shared/reference/rm75.md).
     Frames follow the modified-DH table; every arm joint is revolute about its local z.
     Collision and visual shapes are primitives sized to the arm, not vendor meshes.
     GRIPPER DIMENSIONS LIVE ONLY IN THIS FILE (section "gripper" below): the code reads the
     stroke and finger geometry from here, so measured values replace them in one place. The TCP
     offset from the flange is robot.tcp_offset_m in assets/config/default.yaml; the `tcp` link
     below must agree with it (the kinematic chain refuses the file otherwise). -->
<robot name="rm75_b">
  <material name="arm_grey"><color rgba="0.82 0.83 0.85 1"/></material>
  <material name="joint_dark"><color rgba="0.25 0.27 0.30 1"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0.00049987 5.2709e-05 0.060019" rpy="0 0 0"/>
      <mass value="1.862"/>
      <inertia ixx="0.0017232" ixy="-3.1058e-06" ixz="-3.7924e-05" iyy="0.0017051" iyz="1.3691e-06" izz="0.00090158"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="arm_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
  </link>
  <link name="link_1">
    <inertial>
      <origin xyz="0.000241 -0.013273 -0.00995" rpy="0 0 0"/>
      <mass value="1.574"/>
      <inertia ixx="0.002487573" ixy="9.663e-06" ixz="-7.909e-06" iyy="0.002321038" iyz="0.000179393" izz="0.001450554"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
      <material name="joint_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
    </collision>
  </link>
  <link name="link_2">
    <inertial>
      <origin xyz="-0.000357 -0.106789 0.005329" rpy="0 0 0"/>
      <mass value="1.217"/>
      <inertia ixx="0.003494121" ixy="2.921e-06" ixz="-5.613e-06" iyy="0.000892721" iyz="-0.000583884" izz="0.00344408"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.128 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.256"/></geometry>
      <material name="arm_grey"/>
    </visual>
    <collision>
      <origin xyz="0 -0.128 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.256"/></geometry>
    </collision>
  </link>
  <link name="link_3">
    <inertial>
      <origin xyz="3e-06 -0.01398 -0.011324" rpy="0 0 0"/>
      <mass value="1.11"/>
      <inertia ixx="0.001836663" ixy="2.259e-06" ixz="-4.216e-06" iyy="0.001498875" iyz="3.7167e-05" izz="0.001062545"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
      <material name="joint_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="link_4">
    <inertial>
      <origin xyz="-5e-06 -0.084658 0.004747" rpy="0 0 0"/>
      <mass value="0.685"/>
      <inertia ixx="0.001282444" ixy="-5.51e-07" ixz="-6.3e-07" iyy="0.000373013" iyz="-0.000232084" izz="0.001256177"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.105 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.21"/></geometry>
      <material name="arm_grey"/>
    </visual>
    <collision>
      <origin xyz="0 -0.105 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.21"/></geometry>
    </collision>
  </link>
  <link name="link_5">
    <inertial>
      <origin xyz="7.8e-05 -0.012937 -0.008781" rpy="0 0 0"/>
      <mass value="0.619"/>
      <inertia ixx="0.000627336" ixy="1.636e-06" ixz="-1.345e-06" iyy="0.000542455" iyz="3.497e-05" izz="0.000370291"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.09"/></geometry>
      <material name="joint_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.09"/></geometry>
    </collision>
  </link>
  <link name="link_6">
    <inertial>
      <origin xyz="-1.4e-05 -0.078524 0.002819" rpy="0 0 0"/>
      <mass value="0.602"/>
      <inertia ixx="0.000780774" ixy="-1.21e-07" ixz="-4.69e-07" iyy="0.000289973" iyz="-0.000120513" izz="0.000763955"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.072 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.035" length="0.144"/></geometry>
      <material name="arm_grey"/>
    </visual>
    <collision>
      <origin xyz="0 -0.072 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.035" length="0.144"/></geometry>
    </collision>
  </link>
  <link name="link_7">
    <inertial>
      <origin xyz="0.001094 -7.7e-05 -0.010119" rpy="0 0 0"/>
      <mass value="0.107"/>
      <inertia ixx="4.4123e-05" ixy="-6.4e-08" ixz="3e-07" iyy="3.5078e-05" iyz="-2.9e-08" izz="6.5445e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.02"/></geometry>
      <material name="joint_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.2405" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.106" upper="3.106" effort="60" velocity="3.14"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.2689" upper="2.2689" effort="60" velocity="3.14"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 -0.256 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.106" upper="3.106" effort="30" velocity="3.14"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.356" upper="2.356" effort="30" velocity="3.14"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 -0.21 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.106" upper="3.106" effort="10" velocity="3.14"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.234" upper="2.234" effort="10" velocity="3.14"/>
  </joint>
  <joint name="joint_7" type="revolute">
    <parent link="link_6"/>
    <child link="link_7"/>
    <origin xyz="0 -0.144 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28" upper="6.28" effort="10" velocity="3.14"/>
  </joint>
  <!-- ===================== gripper (generic two-finger parallel jaw) =====================
       Flange (link_7 origin, z out of the flange) -> gripper_base: housing 0-0.06 m, palm
       0.06-0.09 m; fingers 0.05 m long from the palm (0.09-0.14 m); each finger slides 0-0.04 m
       along +-x (opening 0-0.08 m, the EG2-4C2-like stroke); tcp = centre between the finger
       pads, 0.13 m beyond the flange, z = approach direction, x = closing direction. -->
  <link name="gripper_base">
    <inertial><origin xyz="0 0 0.045" rpy="0 0 0"/><mass value="0.4"/>
      <inertia ixx="0.0003925" ixy="0" ixz="0" iyy="0.0003925" iyz="0" izz="0.000245"/></inertial>
    <visual><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.06"/></geometry><material name="joint_dark"/></visual>
    <visual><origin xyz="0 0 0.075" rpy="0 0 0"/><geometry><box size="0.11 0.035 0.03"/></geometry><material name="joint_dark"/></visual>
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.06"/></geometry></collision>
    <collision><origin xyz="0 0 0.075" rpy="0 0 0"/><geometry><box size="0.11 0.035 0.03"/></geometry></collision>
  </link>
  <joint name="gripper_mount" type="fixed">
    <parent link="link_7"/><child link="gripper_base"/><origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="finger_left">
    <inertial><origin xyz="0.006 0 0.025" rpy="0 0 0"/><mass value="0.05"/>
      <inertia ixx="1.30208e-05" ixy="0" ixz="0" iyy="1.10167e-05" iyz="0" izz="3.20417e-06"/></inertial>
    <visual><origin xyz="0.006 0 0.025" rpy="0 0 0"/><geometry><box size="0.012 0.025 0.05"/></geometry><material name="arm_grey"/></visual>
    <collision><origin xyz="0.006 0 0.025" rpy="0 0 0"/><geometry><box size="0.012 0.025 0.05"/></geometry></collision>
  </link>
  <joint name="finger_left_joint" type="prismatic">
    <parent link="gripper_base"/><child link="finger_left"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="40" velocity="0.1"/>
  </joint>
  <link name="finger_right">
    <inertial><origin xyz="-0.006 0 0.025" rpy="0 0 0"/><mass value="0.05"/>
      <inertia ixx="1.30208e-05" ixy="0" ixz="0" iyy="1.10167e-05" iyz="0" izz="3.20417e-06"/></inertial>
    <visual><origin xyz="-0.006 0 0.025" rpy="0 0 0"/><geometry><box size="0.012 0.025 0.05"/></geometry><material name="arm_grey"/></visual>
    <collision><origin xyz="-0.006 0 0.025" rpy="0 0 0"/><geometry><box size="0.012 0.025 0.05"/></geometry></collision>
  </link>
  <joint name="finger_right_joint" type="prismatic">
    <parent link="gripper_base"/><child link="finger_right"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/><axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.04" effort="40" velocity="0.1"/>
    <mimic joint="finger_left_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="tcp"/>
  <joint name="tcp_joint" type="fixed">
    <parent link="gripper_base"/><child link="tcp"/><origin xyz="0 0 0.13" rpy="0 0 0"/>
  </joint>
</robot>
