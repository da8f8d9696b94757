<?xml version="1.0"?>
<!--
  Baxter (Rethink Robotics) holding a pen: the project's own robot description.

  Written for this project from the published Baxter figures, the
  baxter_common v1.2.0 xacro values (baxter_description/urdf/baxter_base,
  pedestal, and rethink_ee_description electric gripper): every joint origin,
  limit, damping and every link inertial below is those figures as printed.
  SI units throughout (m, kg, kg*m^2, rad, N*m, rad/s).

  Where the project departs from the published description it says so in a
  comment next to the change. In short:
    - geometry is primitives only (no meshes); torso, pedestal, head and screen
      shapes are the project's own simple boxes and spheres;
    - the electric gripper is rigid (fingers fixed, closed), with realistic
      gripper-base and finger inertias in place of the published ones;
    - a felt-tip pen is held in the right gripper (right_pen, right_pen_tip).

  `base` is 0.93 m above the floor.
-->
<robot name="baxter">

  <!-- Materials -->
  <material name="baxter_red"><color rgba="0.6 0.1 0.1 1"/></material>
  <material name="dark_grey"><color rgba="0.2 0.2 0.2 1"/></material>
  <material name="pedestal_grey"><color rgba="0.35 0.35 0.35 1"/></material>
  <material name="black"><color rgba="0.05 0.05 0.05 1"/></material>
  <material name="display_black"><color rgba="0 0 0 1"/></material>
  <material name="pen_blue"><color rgba="0.1 0.25 0.8 1"/></material>
  <material name="pen_tip_black"><color rgba="0.02 0.02 0.02 1"/></material>

  <!-- ============================== Body ============================== -->
  <link name="base"/>
  <joint name="torso_t0" type="fixed">
    <parent link="base"/>
    <child link="torso"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="35.336455"/>
      <inertia ixx="1.849155" ixy="-0.000354" ixz="-0.154188" iyy="1.662671" iyz="0.003292" izz="0.802239"/>
    </inertial>
    <!-- Published torso geometry is a mesh; here a box 0.35 x 0.40 x 0.60 whose top face is at
         the arm-mount height (z 0.118588), so the mounts sit on its top corners, and a neck
         column from that face up to the head pan joint (z 0.686). -->
    <visual>
      <origin xyz="0 0 -0.181412" rpy="0 0 0"/>
      <geometry><box size="0.35 0.40 0.60"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.181412" rpy="0 0 0"/>
      <geometry><box size="0.35 0.40 0.60"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.02 0 0.402294" rpy="0 0 0"/>
      <geometry><box size="0.16 0.24 0.567412"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="-0.02 0 0.402294" rpy="0 0 0"/>
      <geometry><box size="0.16 0.24 0.567412"/></geometry>
    </collision>
  </link>
  <joint name="pedestal_fixed" type="fixed">
    <parent link="torso"/>
    <child link="pedestal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="pedestal">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="60.86397744"/>
      <inertia ixx="5.0635929" ixy="0.00103417" ixz="0.80199628" iyy="6.08689388" iyz="0.00105311" izz="4.96191932"/>
    </inertial>
    <!-- Published pedestal geometry is a mesh; here a column from the torso box bottom
         (z -0.481412) to the floor (z -0.93) and a foot plate on the floor. -->
    <visual>
      <origin xyz="0 0 -0.705706" rpy="0 0 0"/>
      <geometry><box size="0.30 0.30 0.448588"/></geometry>
      <material name="pedestal_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.705706" rpy="0 0 0"/>
      <geometry><box size="0.30 0.30 0.448588"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.91" rpy="0 0 0"/>
      <geometry><box size="0.60 0.60 0.04"/></geometry>
      <material name="pedestal_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.91" rpy="0 0 0"/>
      <geometry><box size="0.60 0.60 0.04"/></geometry>
    </collision>
  </link>
  <joint name="head_pan" type="revolute">
    <parent link="torso"/>
    <child link="head"/>
    <origin xyz="0.06 0 0.686" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3963" upper="1.3963" effort="50000" velocity="10000"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.547767"/>
      <inertia ixx="0.004641" ixy="0.000159" ixz="0.000242" iyy="0.003295" iyz="-0.001324" izz="0.003415"/>
    </inertial>
    <!-- Pan hub (the published head visual is a mesh). -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <!-- Collision: the two published head spheres (r 0.22). In baxter_common they hang from
         `base` at (0.11 0 0.75) + (-0.07 -/+0.04 0); here they are on the head, at the same
         place when head_pan = 0. -->
    <collision>
      <origin xyz="-0.02 -0.04 0.064" rpy="0 0 0"/>
      <geometry><sphere radius="0.22"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.02 0.04 0.064" rpy="0 0 0"/>
      <geometry><sphere radius="0.22"/></geometry>
    </collision>
  </link>
  <joint name="head_nod" type="fixed">
    <parent link="head"/>
    <child link="screen"/>
    <origin xyz="0.1227 0 0" rpy="1.75057 0 1.5707963267948966"/>
  </joint>
  <link name="screen">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.440171"/>
      <inertia ixx="0.004006" ixy="0.000230" ixz="0.000002" iyy="0.002800" iyz="0.000029" izz="0.001509"/>
    </inertial>
    <!-- Screen housing (published: mesh): a thin box just behind the display, with the
         display's tilt. -->
    <visual>
      <origin xyz="0 -0.011859 -0.015455" rpy="0.2618 0 0"/>
      <geometry><box size="0.30 0.22 0.03"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 -0.011859 -0.015455" rpy="0.2618 0 0"/>
      <geometry><box size="0.30 0.22 0.03"/></geometry>
    </collision>
  </link>
  <joint name="display_joint" type="fixed">
    <parent link="screen"/>
    <child link="display"/>
    <origin xyz="0 -0.016 0" rpy="0 0 0"/>
  </joint>
  <link name="display">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0.2618 0 0"/>
      <geometry><box size="0.218 0.16 0.001"/></geometry>
      <material name="display_black"/>
    </visual>
  </link>
  <joint name="head_camera" type="fixed">
    <parent link="head"/>
    <child link="head_camera"/>
    <origin xyz="0.12839 0 0.06368" rpy="1.75057 0 1.5707963267948966"/>
  </joint>
  <link name="head_camera">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>
  <joint name="sonar_s0" type="fixed">
    <parent link="torso"/>
    <child link="sonar_ring"/>
    <origin xyz="0.0947 0 0.817" rpy="0 0 0"/>
  </joint>
  <link name="sonar_ring">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>
  <joint name="right_torso_itb_fixed" type="fixed">
    <parent link="torso"/>
    <child link="right_torso_itb"/>
    <origin xyz="-0.08897 -0.15593 0.389125" rpy="1.5707963267948966 0 0"/>
  </joint>
  <link name="right_torso_itb">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>
  <joint name="left_torso_itb_fixed" type="fixed">
    <parent link="torso"/>
    <child link="left_torso_itb"/>
    <origin xyz="-0.08897 0.15593 0.389125" rpy="-1.5707963267948966 3.1415 0"/>
  </joint>
  <link name="left_torso_itb">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>

  <!-- ============================== Right arm ============================== -->
  <!-- Nominal mount; each real robot publishes its own measured value. -->
  <joint name="right_torso_arm_mount" type="fixed">
    <parent link="torso"/>
    <child link="right_arm_mount"/>
    <origin xyz="0.024645 -0.219645 0.118588" rpy="0 0 -0.7854"/>
  </joint>
  <link name="right_arm_mount">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>
  <joint name="right_s0" type="revolute">
    <parent link="right_arm_mount"/>
    <child link="right_upper_shoulder"/>
    <origin xyz="0.055695 0 0.011038" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.70168" upper="1.70168" effort="50" velocity="1.5"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <link name="right_upper_shoulder">
    <inertial>
      <origin xyz="0.01783 0.00086 0.19127" rpy="0 0 0"/>
      <mass value="5.70044"/>
      <inertia ixx="0.04709102262" ixy="0.00012787556" ixz="0.00614870039" iyy="0.03766976455" iyz="0.00078086899" izz="0.03595988478"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2722"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2722"/></geometry>
    </collision>
  </link>
  <joint name="right_s1" type="revolute">
    <parent link="right_upper_shoulder"/>
    <child link="right_lower_shoulder"/>
    <origin xyz="0.069 0 0.27035" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.147" upper="1.047" effort="50" velocity="1.5"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <link name="right_lower_shoulder">
    <inertial>
      <origin xyz="0.06845 0.00269 -0.00529" rpy="0 0 0"/>
      <mass value="3.22698"/>
      <inertia ixx="0.01175209419" ixy="-0.00030096398" ixz="0.00207675762" iyy="0.0278859752" iyz="-0.00018821993" izz="0.02078749298"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="right_e0_fixed" type="fixed">
    <parent link="right_lower_shoulder"/>
    <child link="right_upper_elbow_visual"/>
    <origin xyz="0.107 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <link name="right_upper_elbow_visual">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1365" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.273"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1365" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.273"/></geometry>
    </collision>
  </link>
  <joint name="right_e0" type="revolute">
    <parent link="right_lower_shoulder"/>
    <child link="right_upper_elbow"/>
    <origin xyz="0.102 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05418" upper="3.05418" effort="50" velocity="1.5"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <link name="right_upper_elbow">
    <inertial>
      <origin xyz="-0.00276 0.00132 0.18086" rpy="0 0 0"/>
      <mass value="4.31272"/>
      <inertia ixx="0.02661733557" ixy="0.00029270634" ixz="0.00392189887" iyy="0.02844355207" iyz="0.0010838933" izz="0.01248008322"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0535" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.107"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0535" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.107"/></geometry>
    </collision>
  </link>
  <joint name="right_e1" type="revolute">
    <parent link="right_upper_elbow"/>
    <child link="right_lower_elbow"/>
    <origin xyz="0.069 0 0.26242" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="2.618" effort="50" velocity="1.5"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <link name="right_lower_elbow">
    <inertial>
      <origin xyz="0.02611 0.00159 -0.01117" rpy="0 0 0"/>
      <mass value="2.07206"/>
      <inertia ixx="0.00711582686" ixy="0.00036036173" ixz="0.0007459496" iyy="0.01318227876" iyz="-0.00019663418" izz="0.00926852064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.10"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.10"/></geometry>
    </collision>
  </link>
  <joint name="right_w0_fixed" type="fixed">
    <parent link="right_lower_elbow"/>
    <child link="right_upper_forearm_visual"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <link name="right_upper_forearm_visual">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.136" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.272"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.136" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.272"/></geometry>
    </collision>
  </link>
  <joint name="right_w0" type="revolute">
    <parent link="right_lower_elbow"/>
    <child link="right_upper_forearm"/>
    <origin xyz="0.10359 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <link name="right_upper_forearm">
    <inertial>
      <origin xyz="-0.00168 0.0046 0.13952" rpy="0 0 0"/>
      <mass value="2.24665"/>
      <inertia ixx="0.01667742825" ixy="0.00018403705" ixz="0.00018657629" iyy="0.01675457264" iyz="-0.00064732352" izz="0.0037463115"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.044" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.088"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.044" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.088"/></geometry>
    </collision>
  </link>
  <joint name="right_w0_to_itb_fixed" type="fixed">
    <parent link="right_upper_forearm"/>
    <child link="right_arm_itb"/>
    <origin xyz="-0.0565 0 0.12" rpy="-1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <link name="right_arm_itb">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>
  <joint name="right_w1" type="revolute">
    <parent link="right_upper_forearm"/>
    <child link="right_lower_forearm"/>
    <origin xyz="0.01 0 0.2707" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="2.094" effort="15" velocity="4.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <link name="right_lower_forearm">
    <inertial>
      <origin xyz="0.06041 0.00697 0.006" rpy="0 0 0"/>
      <mass value="1.60979"/>
      <inertia ixx="0.00387607152" ixy="-0.00044384784" ixz="-0.00021115038" iyy="0.00700537914" iyz="0.00015348067" izz="0.0055275524"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.10"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.10"/></geometry>
    </collision>
  </link>
  <joint name="right_w2" type="revolute">
    <parent link="right_lower_forearm"/>
    <child link="right_wrist"/>
    <origin xyz="0.115975 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <link name="right_wrist">
    <inertial>
      <origin xyz="0.00198 0.00125 0.01855" rpy="0 0 0"/>
      <mass value="0.35093"/>
      <inertia ixx="0.00025289155" ixy="0.00000575311" ixz="-0.00000159345" iyy="0.0002688601" iyz="-0.00000519818" izz="0.0003074118"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.165"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.165"/></geometry>
    </collision>
  </link>
  <joint name="right_hand" type="fixed">
    <parent link="right_wrist"/>
    <child link="right_hand"/>
    <origin xyz="0 0 0.11355" rpy="0 0 0"/>
  </joint>
  <link name="right_hand">
    <inertial>
      <origin xyz="0.01093 0.00042 -0.01532" rpy="0 0 0"/>
      <mass value="0.19125"/>
      <inertia ixx="0.00017588" ixy="0.00000147073" ixz="0.0000243633" iyy="0.00021166377" iyz="0.00000172689" izz="0.00023745397"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0232" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0464"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0232" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0464"/></geometry>
    </collision>
  </link>
  <!-- Hand sensor frames. baxter_common names each of these joints like its child link;
       here the joints carry a _joint suffix. -->
  <joint name="right_hand_camera_joint" type="fixed">
    <parent link="right_hand"/>
    <child link="right_hand_camera"/>
    <origin xyz="0.03825 0.012 0.015355" rpy="0 0 -1.5707963267948966"/>
  </joint>
  <link name="right_hand_camera">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>
  <joint name="right_hand_camera_axis_joint" type="fixed">
    <parent link="right_hand"/>
    <child link="right_hand_camera_axis"/>
    <origin xyz="0.03825 0.012 0.015355" rpy="0 0 0"/>
  </joint>
  <link name="right_hand_camera_axis">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>
  <joint name="right_hand_range_joint" type="fixed">
    <parent link="right_hand"/>
    <child link="right_hand_range"/>
    <origin xyz="0.032 -0.020245 0.0288" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <link name="right_hand_range">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>
  <joint name="right_hand_accelerometer_joint" type="fixed">
    <parent link="right_hand"/>
    <child link="right_hand_accelerometer"/>
    <origin xyz="0.00198 0.000133 -0.0146" rpy="0 0 0"/>
  </joint>
  <link name="right_hand_accelerometer">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>
  <!-- Right electric gripper, standard narrow fingers (finger length 0.075).
       baxter_common names the base joint `right_gripper_base`; here `right_gripper_base_joint`. -->
  <joint name="right_gripper_base_joint" type="fixed">
    <parent link="right_hand"/>
    <child link="right_gripper_base"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
  </joint>
  <link name="right_gripper_base">
    <!-- Mass 0.3 kg as published. The published inertia (2e-8 to 3e-8 kg*m^2) is far too small
         for a 0.3 kg body; here the solid-box inertia of a 0.3 kg box 0.08 x 0.05 x 0.05 m
         about its centre, which is also taken as the centre of mass (published: z 0). -->
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000125" ixy="0" ixz="0" iyy="0.0002225" iyz="0" izz="0.0002225"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.08 0.05 0.05"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.08 0.05 0.05"/></geometry>
    </collision>
  </link>
  <!-- Fingers closed on the 15 mm pen: inner faces at y = +/-0.0075. In baxter_common
       the fingers are prismatic joints along y (slot 2: y = -/+0.0015 when closed, stroke
       0.020833) named r_gripper_l_finger_joint / r_gripper_r_finger_joint; this project does
       not move the gripper, so they are fixed. -->
  <joint name="right_gripper_l_finger_joint" type="fixed">
    <parent link="right_gripper_base"/>
    <child link="right_gripper_l_finger"/>
    <origin xyz="0 0.0075 0.02" rpy="0 0 0"/>
  </joint>
  <link name="right_gripper_l_finger">
    <!-- Finger 0.02 kg + tip 0.01 kg. The published finger inertias (0.01 kg*m^2) are far
         too large; here the solid-box inertia of the finger box. -->
    <inertial>
      <origin xyz="0 0.00325 0.0375" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="1.4168125e-05" ixy="0" ixz="0" iyy="1.480640625e-05" iyz="0" izz="8.4953125e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0.00325 0.0375" rpy="0 0 0"/>
      <geometry><box size="0.01725 0.0065 0.075"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0.00325 0.0375" rpy="0 0 0"/>
      <geometry><box size="0.01725 0.0065 0.075"/></geometry>
    </collision>
  </link>
  <joint name="right_gripper_r_finger_joint" type="fixed">
    <parent link="right_gripper_base"/>
    <child link="right_gripper_r_finger"/>
    <origin xyz="0 -0.0075 0.02" rpy="0 0 0"/>
  </joint>
  <link name="right_gripper_r_finger">
    <!-- Finger 0.02 kg + tip 0.01 kg. The published finger inertias (0.01 kg*m^2) are far
         too large; here the solid-box inertia of the finger box. -->
    <inertial>
      <origin xyz="0 -0.00325 0.0375" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="1.4168125e-05" ixy="0" ixz="0" iyy="1.480640625e-05" iyz="0" izz="8.4953125e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.00325 0.0375" rpy="0 0 0"/>
      <geometry><box size="0.01725 0.0065 0.075"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 -0.00325 0.0375" rpy="0 0 0"/>
      <geometry><box size="0.01725 0.0065 0.075"/></geometry>
    </collision>
  </link>
  <!-- Endpoint: finger_length 0.075 + 0.02. Dummy inertial as for the other frames
       (published: mass 0.0001 with a zero tensor). -->
  <joint name="right_endpoint" type="fixed">
    <parent link="right_gripper_base"/>
    <child link="right_gripper"/>
    <origin xyz="0 0 0.095" rpy="0 0 0"/>
  </joint>
  <link name="right_gripper">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>
  <!-- Pen (project addition): a felt-tip marker 0.13 m long, 15 mm thick, 0.015 kg, held
       between the right fingers. Its top end is at the finger roots (gripper_base z 0.02) and
       its axis is the approach axis (gripper_base z), so the tip is 0.175 m along hand z. -->
  <joint name="right_pen_joint" type="fixed">
    <parent link="right_gripper_base"/>
    <child link="right_pen"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
  </joint>
  <link name="right_pen">
    <!-- Solid cylinder, 0.015 kg, r 0.0075, length 0.13, about its centre of mass. -->
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="2.13359375e-05" ixy="0" ixz="0" iyy="2.13359375e-05" iyz="0" izz="4.21875e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0575" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0075" length="0.115"/></geometry>
      <material name="pen_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0575" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0075" length="0.115"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.1225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0025" length="0.015"/></geometry>
      <material name="pen_tip_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0025" length="0.015"/></geometry>
    </collision>
  </link>
  <joint name="right_pen_tip_joint" type="fixed">
    <parent link="right_pen"/>
    <child link="right_pen_tip"/>
    <origin xyz="0 0 0.13" rpy="0 0 0"/>
  </joint>
  <!-- The felt tip's end point (a frame only). -->
  <link name="right_pen_tip"/>

  <!-- ============================== Left arm ============================== -->
  <!-- Nominal mount; each real robot publishes its own measured value. -->
  <joint name="left_torso_arm_mount" type="fixed">
    <parent link="torso"/>
    <child link="left_arm_mount"/>
    <origin xyz="0.024645 0.219645 0.118588" rpy="0 0 0.7854"/>
  </joint>
  <link name="left_arm_mount">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>
  <joint name="left_s0" type="revolute">
    <parent link="left_arm_mount"/>
    <child link="left_upper_shoulder"/>
    <origin xyz="0.055695 0 0.011038" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.70168" upper="1.70168" effort="50" velocity="1.5"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <link name="left_upper_shoulder">
    <inertial>
      <origin xyz="0.01783 0.00086 0.19127" rpy="0 0 0"/>
      <mass value="5.70044"/>
      <inertia ixx="0.04709102262" ixy="0.00012787556" ixz="0.00614870039" iyy="0.03766976455" iyz="0.00078086899" izz="0.03595988478"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2722"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2722"/></geometry>
    </collision>
  </link>
  <joint name="left_s1" type="revolute">
    <parent link="left_upper_shoulder"/>
    <child link="left_lower_shoulder"/>
    <origin xyz="0.069 0 0.27035" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.147" upper="1.047" effort="50" velocity="1.5"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <link name="left_lower_shoulder">
    <inertial>
      <origin xyz="0.06845 0.00269 -0.00529" rpy="0 0 0"/>
      <mass value="3.22698"/>
      <inertia ixx="0.01175209419" ixy="-0.00030096398" ixz="0.00207675762" iyy="0.0278859752" iyz="-0.00018821993" izz="0.02078749298"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="left_e0_fixed" type="fixed">
    <parent link="left_lower_shoulder"/>
    <child link="left_upper_elbow_visual"/>
    <origin xyz="0.107 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <link name="left_upper_elbow_visual">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1365" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.273"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1365" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.273"/></geometry>
    </collision>
  </link>
  <joint name="left_e0" type="revolute">
    <parent link="left_lower_shoulder"/>
    <child link="left_upper_elbow"/>
    <origin xyz="0.102 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05418" upper="3.05418" effort="50" velocity="1.5"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <link name="left_upper_elbow">
    <inertial>
      <origin xyz="-0.00276 0.00132 0.18086" rpy="0 0 0"/>
      <mass value="4.31272"/>
      <inertia ixx="0.02661733557" ixy="0.00029270634" ixz="0.00392189887" iyy="0.02844355207" iyz="0.0010838933" izz="0.01248008322"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0535" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.107"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0535" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.107"/></geometry>
    </collision>
  </link>
  <joint name="left_e1" type="revolute">
    <parent link="left_upper_elbow"/>
    <child link="left_lower_elbow"/>
    <origin xyz="0.069 0 0.26242" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="2.618" effort="50" velocity="1.5"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <link name="left_lower_elbow">
    <inertial>
      <origin xyz="0.02611 0.00159 -0.01117" rpy="0 0 0"/>
      <mass value="2.07206"/>
      <inertia ixx="0.00711582686" ixy="0.00036036173" ixz="0.0007459496" iyy="0.01318227876" iyz="-0.00019663418" izz="0.00926852064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.10"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.10"/></geometry>
    </collision>
  </link>
  <joint name="left_w0_fixed" type="fixed">
    <parent link="left_lower_elbow"/>
    <child link="left_upper_forearm_visual"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <link name="left_upper_forearm_visual">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.136" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.272"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.136" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.272"/></geometry>
    </collision>
  </link>
  <joint name="left_w0" type="revolute">
    <parent link="left_lower_elbow"/>
    <child link="left_upper_forearm"/>
    <origin xyz="0.10359 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <link name="left_upper_forearm">
    <inertial>
      <origin xyz="-0.00168 0.0046 0.13952" rpy="0 0 0"/>
      <mass value="2.24665"/>
      <inertia ixx="0.01667742825" ixy="0.00018403705" ixz="0.00018657629" iyy="0.01675457264" iyz="-0.00064732352" izz="0.0037463115"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.044" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.088"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.044" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.088"/></geometry>
    </collision>
  </link>
  <joint name="left_w0_to_itb_fixed" type="fixed">
    <parent link="left_upper_forearm"/>
    <child link="left_arm_itb"/>
    <origin xyz="-0.0565 0 0.12" rpy="-1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <link name="left_arm_itb">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>
  <joint name="left_w1" type="revolute">
    <parent link="left_upper_forearm"/>
    <child link="left_lower_forearm"/>
    <origin xyz="0.01 0 0.2707" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="2.094" effort="15" velocity="4.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <link name="left_lower_forearm">
    <inertial>
      <origin xyz="0.06041 0.00697 0.006" rpy="0 0 0"/>
      <mass value="1.60979"/>
      <inertia ixx="0.00387607152" ixy="-0.00044384784" ixz="-0.00021115038" iyy="0.00700537914" iyz="0.00015348067" izz="0.0055275524"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.10"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.10"/></geometry>
    </collision>
  </link>
  <joint name="left_w2" type="revolute">
    <parent link="left_lower_forearm"/>
    <child link="left_wrist"/>
    <origin xyz="0.115975 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <link name="left_wrist">
    <inertial>
      <origin xyz="0.00198 0.00125 0.01855" rpy="0 0 0"/>
      <mass value="0.35093"/>
      <inertia ixx="0.00025289155" ixy="0.00000575311" ixz="-0.00000159345" iyy="0.0002688601" iyz="-0.00000519818" izz="0.0003074118"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.165"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.165"/></geometry>
    </collision>
  </link>
  <joint name="left_hand" type="fixed">
    <parent link="left_wrist"/>
    <child link="left_hand"/>
    <origin xyz="0 0 0.11355" rpy="0 0 0"/>
  </joint>
  <link name="left_hand">
    <inertial>
      <origin xyz="0.01093 0.00042 -0.01532" rpy="0 0 0"/>
      <mass value="0.19125"/>
      <inertia ixx="0.00017588" ixy="0.00000147073" ixz="0.0000243633" iyy="0.00021166377" iyz="0.00000172689" izz="0.00023745397"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0232" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0464"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0232" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0464"/></geometry>
    </collision>
  </link>
  <!-- Hand sensor frames. baxter_common names each of these joints like its child link;
       here the joints carry a _joint suffix. -->
  <joint name="left_hand_camera_joint" type="fixed">
    <parent link="left_hand"/>
    <child link="left_hand_camera"/>
    <origin xyz="0.03825 0.012 0.015355" rpy="0 0 -1.5707963267948966"/>
  </joint>
  <link name="left_hand_camera">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>
  <joint name="left_hand_camera_axis_joint" type="fixed">
    <parent link="left_hand"/>
    <child link="left_hand_camera_axis"/>
    <origin xyz="0.03825 0.012 0.015355" rpy="0 0 0"/>
  </joint>
  <link name="left_hand_camera_axis">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>
  <joint name="left_hand_range_joint" type="fixed">
    <parent link="left_hand"/>
    <child link="left_hand_range"/>
    <origin xyz="0.032 -0.020245 0.0288" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <link name="left_hand_range">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>
  <joint name="left_hand_accelerometer_joint" type="fixed">
    <parent link="left_hand"/>
    <child link="left_hand_accelerometer"/>
    <origin xyz="0.00198 0.000133 -0.0146" rpy="0 0 0"/>
  </joint>
  <link name="left_hand_accelerometer">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>
  <!-- Left electric gripper, without its fingers: the left arm only carries the hand camera,
       and closed fingers hang 4 to 12 cm in front of its lens, hiding a corner of the sheet in
       the top of the picture. The endpoint frame stays where standard fingers would put it.
       baxter_common names the base joint `left_gripper_base`; here `left_gripper_base_joint`. -->
  <joint name="left_gripper_base_joint" type="fixed">
    <parent link="left_hand"/>
    <child link="left_gripper_base"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
  </joint>
  <link name="left_gripper_base">
    <!-- Mass 0.3 kg as published. The published inertia (2e-8 to 3e-8 kg*m^2) is far too small
         for a 0.3 kg body; here the solid-box inertia of a 0.3 kg box 0.08 x 0.05 x 0.05 m
         about its centre, which is also taken as the centre of mass (published: z 0). -->
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000125" ixy="0" ixz="0" iyy="0.0002225" iyz="0" izz="0.0002225"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.08 0.05 0.05"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.08 0.05 0.05"/></geometry>
    </collision>
  </link>
  <!-- Endpoint: finger_length 0.075 + 0.02. Dummy inertial as for the other frames
       (published: mass 0.0001 with a zero tensor). -->
  <joint name="left_endpoint" type="fixed">
    <parent link="left_gripper_base"/>
    <child link="left_gripper"/>
    <origin xyz="0 0 0.095" rpy="0 0 0"/>
  </joint>
  <link name="left_gripper">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>

</robot>
