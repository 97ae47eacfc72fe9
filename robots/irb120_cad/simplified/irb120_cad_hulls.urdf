<?xml version="1.0"?>
<!-- ABB IRB 120-3/0.58 with simplified link surfaces: the coarse convex hulls of ABB's CAD
     (../meshes/collision/, Apache 2.0: ../LICENSE) as what the tracker holds, for the model-error
     sweep (scenarios/sweeps/model_error.yaml, docs/model_error.md). The joints, limits, frames and
     inertials are ../irb120_cad.urdf's; only the visual meshes differ. -->
<robot name="abb_irb120_3_58">
  <material name="abb_orange"><color rgba="1.0 0.43 0.0 1.0"/></material>
  <material name="abb_grey"><color rgba="0.55 0.55 0.55 1.0"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="-0.0414430059995831 0 0.0680454688984104" rpy="0 0 0"/>
      <mass value="9.47874863747991"/>
      <inertia ixx="0.0391132160823757" ixy="0" ixz="-0.00708876250871795" iyy="0.0806225892155028" iyz="0" izz="0.0809021585691243"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/collision/base_link.stl"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/collision/base_link.stl"/></geometry>
    </collision>
  </link>
  <link name="link_1">
    <inertial>
      <origin xyz="0 -0.0132258743034534 0.257963287115943" rpy="0 0 0"/>
      <mass value="5.15807890971514"/>
      <inertia ixx="0.0224032677467903" ixy="0" ixz="0" iyy="0.0198322936996999" iyz="0.00189295597204124" izz="0.0161961198090319"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/collision/link_1.stl"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/collision/link_1.stl"/></geometry>
    </collision>
  </link>
  <link name="link_2">
    <inertial>
      <origin xyz="0 0.0849999999997096 0.124680417043996" rpy="0 0 0"/>
      <mass value="3.30125031488312"/>
      <inertia ixx="0.0387756302491124" ixy="0" ixz="0" iyy="0.0403413587014873" iyz="0" izz="0.00354647864145521"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/collision/link_2.stl"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/collision/link_2.stl"/></geometry>
    </collision>
  </link>
  <link name="link_3">
    <inertial>
      <origin xyz="-0.0123701792077366 4.08719346049716e-06 0.04442504192002" rpy="0 0 0"/>
      <mass value="4.75982630771262"/>
      <inertia ixx="0.0128837328421976" ixy="5.11614040521619e-08" ixz="0.000840912655372694" iyy="0.0250344767676324" iyz="-4.97543698722431e-07" izz="0.0204757873931354"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/collision/link_3.stl"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/collision/link_3.stl"/></geometry>
    </collision>
  </link>
  <link name="link_4">
    <inertial>
      <origin xyz="0.198721501705921 0 0.00223781569965215" rpy="0 0 0"/>
      <mass value="1.82696120856043"/>
      <inertia ixx="0.00217096841623114" ixy="0" ixz="0.00012679556140985" iyy="0.00722033773782529" iyz="0" izz="0.00758506810203082"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/collision/link_4.stl"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/collision/link_4.stl"/></geometry>
    </collision>
  </link>
  <link name="link_5">
    <inertial>
      <origin xyz="0.014887623220156 0 0" rpy="0 0 0"/>
      <mass value="0.455430876016484"/>
      <inertia ixx="0.000241986470093793" ixy="0" ixz="0" iyy="0.000414906475451685" iyz="0" izz="0.000421325407009824"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/collision/link_5.stl"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/collision/link_5.stl"/></geometry>
    </collision>
  </link>
  <link name="link_6">
    <inertial>
      <origin xyz="-0.00499999999999998 0 0" rpy="0 0 0"/>
      <mass value="0.0197037454574566"/>
      <inertia ixx="3.97533456874984e-06" ixy="0" ixz="0" iyy="2.15186516318705e-06" iyz="0" izz="2.15186516318705e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/collision/link_6.stl"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/collision/link_6.stl"/></geometry>
    </collision>
  </link>
  <link name="flange"/>
  <link name="tool0"/>
  <joint name="joint_1" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.87979326579064" upper="2.87979326579064" effort="100" velocity="4.36332312998582"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <origin xyz="0 0 0.29" rpy="0 0 0"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.91986217719376" upper="1.91986217719376" effort="120" velocity="4.36332312998582"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <origin xyz="0 0 0.27" rpy="0 0 0"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.91986217719376" upper="1.22173047639603" effort="60" velocity="4.36332312998582"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.79252680319093" upper="2.79252680319093" effort="20" velocity="5.58505360638185"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <origin xyz="0.302 0 0" rpy="0 0 0"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023932" upper="2.0943951023932" effort="20" velocity="5.58505360638185"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <origin xyz="0.072 0 0" rpy="0 0 0"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="1 0 0"/>
    <limit lower="-6.98131700797732" upper="6.98131700797732" effort="12" velocity="7.33038285837618"/>
  </joint>
  <joint name="joint_6-flange" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="link_6"/>
    <child link="flange"/>
  </joint>
  <joint name="flange-tool0" type="fixed">
    <origin xyz="0 0 0" rpy="0 1.5707963267949 0"/>
    <parent link="flange"/>
    <child link="tool0"/>
  </joint>
</robot>
