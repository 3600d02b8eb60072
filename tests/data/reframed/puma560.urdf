<robot name="puma560">
  <material name="grey"><color rgba="0.6 0.6 0.65 1" /></material>
  <material name="orange"><color rgba="0.95 0.55 0.15 1" /></material>
  
  <link name="world">
  </link>
  
  <link name="base_link">
    <visual>
      <origin xyz="0 0 -0.33" rpy="0 0 0" />
      <geometry><cylinder radius="0.096" length="0.66" /></geometry>
      <material name="grey" />
    </visual>
  </link>
  <joint name="base_joint" type="fixed">
    <parent link="world" />
    <child link="base_link" />
    <origin xyz="0 0 0" rpy="0 0 0" />
  </joint>
  <joint name="joint1" type="revolute">
    <parent link="base_link" />
    <child link="link1" />
    <origin xyz="0.0 0.0 -0.11806789412840919" rpy="0.0 -0.0 -2.6627991604817947" />
    <axis xyz="0 0 1" />
    <limit lower="-2.792526803190927" upper="2.792526803190927" effort="97.6" velocity="8" />
  </joint>
  
  <link name="link1">
    <inertial>
      <origin xyz="0.0 0.0 0.11806789412840919" rpy="0.0 -0.0 2.6627991604817947" />
      <mass value="0" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0.35" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.11806789412840919" rpy="0.0 -0.0 2.6627991604817947" />
      <geometry><cylinder radius="0.06" length="0.15" /></geometry>
      <material name="grey" />
    </visual>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1" />
    <child link="link2" />
    <origin xyz="0.023669537466055553 0.045599166434608054 0.11806789412840919" rpy="1.5707963267948966 -0.32288570640794934 2.6627991604817947" />
    <axis xyz="0 0 1" />
    <limit lower="-0.7853981633974483" upper="3.9269908169872414" effort="186.4" velocity="10" />
  </joint>
  
  <link name="link2">
    <inertial>
      <origin xyz="0.06638983975259166 -0.01588676108038389 0.17612363399978456" rpy="0.0 -0.0 -0.32288570640794934" />
      <mass value="17.4" />
      <inertia ixx="0.13" ixy="0" ixz="0" iyy="0.524" iyz="0" izz="0.539" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.051376366000215445" rpy="0.0 -0.0 -0.32288570640794934" />
      <geometry><cylinder radius="0.06" length="0.15" /></geometry>
      <material name="grey" />
    </visual>
    <visual>
      <origin xyz="0.20474309121721448 -0.06850603330232602 -0.051376366000215445" rpy="0.32288570640794934 1.5707963267948966 0.0" />
      <geometry><cylinder radius="0.041999999999999996" length="0.4318" /></geometry>
      <material name="grey" />
    </visual>
    <visual>
      <origin xyz="0.40948618243442897 -0.13701206660465204 0.02364863399978455" rpy="0.0 -0.0 -0.32288570640794934" />
      <geometry><cylinder radius="0.041999999999999996" length="0.15005" /></geometry>
      <material name="grey" />
    </visual>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2" />
    <child link="link3" />
    <origin xyz="0.40948618243442897 -0.13701206660465204 0.09726437411722347" rpy="0.0 -0.0 2.2872772012131417" />
    <axis xyz="0 0 1" />
    <limit lower="-3.9269908169872414" upper="0.7853981633974483" effort="89.4" velocity="10" />
  </joint>
  
  <link name="link3">
    <inertial>
      <origin xyz="0.035473649331158666 -0.06034583832485872 0.015509259882561076" rpy="0.0 -0.0 -2.610162907621091" />
      <mass value="4.8" />
      <inertia ixx="0.066" ixy="0" ixz="0" iyy="0.0125" iyz="0" izz="0.086" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0014092598825610758" rpy="0.0 -0.0 -2.610162907621091" />
      <geometry><cylinder radius="0.06" length="0.15" /></geometry>
      <material name="grey" />
    </visual>
    <visual>
      <origin xyz="-0.008750146557104512 -0.005143679153018005 0.0014092598825610758" rpy="2.610162907621091 1.5707963267948966 0.0" />
      <geometry><cylinder radius="0.041999999999999996" length="0.0203" /></geometry>
      <material name="grey" />
    </visual>
    <visual>
      <origin xyz="0.0919105767514646 -0.1964111653679931 0.0014092598825610758" rpy="-1.5707963267948966 -0.0 -2.610162907621091" />
      <geometry><cylinder radius="0.041999999999999996" length="0.4318" /></geometry>
      <material name="grey" />
    </visual>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3" />
    <child link="link4" />
    <origin xyz="0.22506421733691703 -0.4229248795935604 0.0014092598825610786" rpy="-1.5707963267948966 -0.14729997343548365 -2.610162907621091" />
    <axis xyz="0 0 1" />
    <limit lower="-1.9198621771937625" upper="2.9670597283903604" effort="24.2" velocity="5" />
  </joint>
  
  <link name="link4">
    <inertial>
      <origin xyz="0.0 0.0 -0.027851507575925794" rpy="0.0 -0.0 0.14729997343548365" />
      <mass value="0.82" />
      <inertia ixx="0.0018" ixy="0" ixz="0" iyy="0.0018" iyz="0" izz="0.0013" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.046851507575925794" rpy="0.0 -0.0 0.14729997343548365" />
      <geometry><cylinder radius="0.06" length="0.15" /></geometry>
      <material name="grey" />
    </visual>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4" />
    <child link="link5" />
    <origin xyz="0.023139880694967866 -0.15595576883474904 -0.04685150757592579" rpy="-1.5707963267948966 0.3886588813651898 -2.9942926801543095" />
    <axis xyz="0 0 1" />
    <limit lower="-1.7453292519943295" upper="1.7453292519943295" effort="20.1" velocity="5" />
  </joint>
  
  <link name="link5">
    <inertial>
      <origin xyz="0.0 0.0 -0.1576631089107881" rpy="0.0 -0.0 2.7529337722246034" />
      <mass value="0.34" />
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0004" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.1576631089107881" rpy="0.0 -0.0 2.7529337722246034" />
      <geometry><cylinder radius="0.06" length="0.15" /></geometry>
      <material name="grey" />
    </visual>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5" />
    <child link="link6" />
    <origin xyz="-0.0004915130407047926 -0.0012003110563542229 -0.1576631089107881" rpy="1.5707963267948966 -0.3184425988523315 -0.38865888136518983" />
    <axis xyz="0 0 1" />
    <limit lower="-4.642575810304916" upper="4.642575810304916" effort="21.3" velocity="5" />
  </joint>
  
  <link name="link6">
    <inertial>
      <origin xyz="0.0 0.0 0.030702952698939218" rpy="0.0 -0.0 2.8231500547374617" />
      <mass value="0.09" />
      <inertia ixx="0.00015" ixy="0" ixz="0" iyy="0.00015" iyz="0" izz="4e-05" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.001297047301060783" rpy="0.0 -0.0 2.8231500547374617" />
      <geometry><cylinder radius="0.06" length="0.15" /></geometry>
      <material name="grey" />
    </visual>
    <visual>
      <origin xyz="0.0 0.0 0.028702952698939216" rpy="0.0 -0.0 2.8231500547374617" />
      <geometry><box size="0.04 0.04 0.06" /></geometry>
      <material name="orange" />
    </visual>
  </link>
</robot>
<!-- re-framed from robots/puma560.urdf by scripts/make_reframed_robots.py -->
