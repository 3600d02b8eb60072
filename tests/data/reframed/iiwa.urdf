<robot name="lbr_iiwa">
  
  <material name="Grey">
    <color rgba="0.2 0.2 0.2 1.0" />
  </material>
  <material name="Orange">
    <color rgba="1.0 0.423529411765 0.0392156862745 1.0" />
  </material>
  <material name="Blue">
  <color rgba="0.5 0.7 1.0 1.0" />      
</material>

  
  
  
  
  
  
  
  
  <link name="lbr_iiwa_link_0">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.1 0 0.07" />
      
      <mass value="0.0" />
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03" />
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <geometry>
        <mesh filename="meshes/link_0.obj" />
      </geometry>
      <material name="Grey" />
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <geometry>
        <mesh filename="meshes/link_0.stl" />
      </geometry>
    </collision>
  </link>
  
  <joint name="lbr_iiwa_joint_1" type="revolute">
    <parent link="lbr_iiwa_link_0" />
    <child link="lbr_iiwa_link_1" />
    <origin rpy="0.0 -0.0 -2.8214418205644467" xyz="0.0 0.0 0.1326464385111313" />
    <axis xyz="0 0 1" />
    <limit effort="300" lower="-2.96705972839" upper="2.96705972839" velocity="10" />
    <dynamics damping="0.5" />
  </joint>
  <link name="lbr_iiwa_link_1">
    <inertial>
      <origin rpy="0.0 -0.0 2.8214418205644467" xyz="0.009441291992614833 0.028475638807763153 0.1448535614888687" />
      <mass value="4" />
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.09" iyz="0" izz="0.02" />
    </inertial>
    <visual>
      <origin rpy="0.0 -0.0 2.8214418205644467" xyz="0.0 0.0 0.024853561488868692" />
      <geometry>
        <mesh filename="meshes/link_1.obj" />
      </geometry>
      <material name="Blue" />
    </visual>
    <collision>
      <origin rpy="0.0 -0.0 2.8214418205644467" xyz="0.0 0.0 0.024853561488868692" />
      <geometry>
        <mesh filename="meshes/link_1.stl" />
      </geometry>
    </collision>
  </link>
  
  <joint name="lbr_iiwa_joint_2" type="revolute">
    <parent link="lbr_iiwa_link_1" />
    <child link="lbr_iiwa_link_2" />
    <origin rpy="-1.5707963267948966 1.070904640047615 2.8214418205644467" xyz="-0.04036778259073272 -0.1217522344847691 0.2273535614888687" />
    <axis xyz="0 0 1" />
    <limit effort="300" lower="-2.09439510239" upper="2.09439510239" velocity="10" />
    <dynamics damping="0.5" />
  </joint>
  <link name="lbr_iiwa_link_2">
    <inertial>
      <origin rpy="0.0 -0.0 2.070688013542178" xyz="-0.051924233752629056 -0.028017208090784788 -0.08626988919199571" />
      <mass value="4" />
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.018" iyz="0" izz="0.044" />
    </inertial>
    <visual>
      <origin rpy="0.0 -0.0 2.070688013542178" xyz="0.0 0.0 -0.12826988919199572" />
      <geometry>
        <mesh filename="meshes/link_2.obj" />
      </geometry>
      <material name="Blue" />
    </visual>
    <collision>
      <origin rpy="0.0 -0.0 2.070688013542178" xyz="0.0 0.0 -0.12826988919199572" />
      <geometry>
        <mesh filename="meshes/link_2.stl" />
      </geometry>
    </collision>
  </link>
  
  <joint name="lbr_iiwa_joint_3" type="revolute">
    <parent link="lbr_iiwa_link_2" />
    <child link="lbr_iiwa_link_3" />
    <origin rpy="-1.5707963267948966 -0.4904778870584786 2.070688013542178" xyz="-0.0526916789894073 -0.028778185361773137 -0.12826988919199572" />
    <axis xyz="0 0 1" />
    <limit effort="300" lower="-2.96705972839" upper="2.96705972839" velocity="10" />
    <dynamics damping="0.5" />
  </joint>
  <link name="lbr_iiwa_link_3">
    <inertial>
      <origin rpy="0.0 -0.0 -2.6511147665313146" xyz="0.014131424696090144 -0.026463235555364985 0.27446170399287356" />
      <mass value="3" />
      <inertia ixx="0.08" ixy="0" ixz="0" iyy="0.075" iyz="0" izz="0.01" />
    </inertial>
    <visual>
      <origin rpy="0.0 -0.0 -2.6511147665313146" xyz="0.0 0.0 0.1444617039928736" />
      <geometry>
        <mesh filename="meshes/link_3.obj" />
      </geometry>
      <material name="Orange" />
    </visual>
    <collision>
      <origin rpy="0.0 -0.0 -2.6511147665313146" xyz="0.0 0.0 0.1444617039928736" />
      <geometry>
        <mesh filename="meshes/link_3.stl" />
      </geometry>
    </collision>
  </link>
  
  <joint name="lbr_iiwa_joint_4" type="revolute">
    <parent link="lbr_iiwa_link_3" />
    <child link="lbr_iiwa_link_4" />
    <origin rpy="-1.5707963267948966 0.10696914819025206 0.49047788705847867" xyz="0.06354422227029466 -0.11899619169937868 0.3599617039928736" />
    <axis xyz="0 0 1" />
    <limit effort="300" lower="-2.09439510239" upper="2.09439510239" velocity="10" />
    <dynamics damping="0.5" />
  </joint>
  <link name="lbr_iiwa_link_4">
    <inertial>
      <origin rpy="0.0 -0.0 3.034623505399541" xyz="-0.007153272928952114 -0.06661704501404968 0.16889982143387697" />
      <mass value="2.7" />
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.029" />
    </inertial>
    <visual>
      <origin rpy="0.0 -0.0 3.034623505399541" xyz="0.0 0.0 0.13489982143387697" />
      <geometry>
        <mesh filename="meshes/link_4.obj" />
      </geometry>
      <material name="Blue" />
    </visual>
    <collision>
      <origin rpy="0.0 -0.0 3.034623505399541" xyz="0.0 0.0 0.13489982143387697" />
      <geometry>
        <mesh filename="meshes/link_4.stl" />
      </geometry>
    </collision>
  </link>
  
  <joint name="lbr_iiwa_joint_5" type="revolute">
    <parent link="lbr_iiwa_link_4" />
    <child link="lbr_iiwa_link_5" />
    <origin rpy="-1.5707963267948966 -0.24635140532354438 3.034623505399541" xyz="-0.0173524752238514 -0.16160024013816413 0.13489982143387697" />
    <axis xyz="0 0 1" />
    <limit effort="300" lower="-2.96705972839" upper="2.96705972839" velocity="10" />
    <dynamics damping="0.5" />
  </joint>
  <link name="lbr_iiwa_link_5">
    <inertial>
      <origin rpy="0.0 -0.0 -2.895241248266249" xyz="0.0050242293198210775 -0.020390368308146136 0.09797078413679988" />
      <mass value="1.7" />
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.018" iyz="0" izz="0.005" />
    </inertial>
    <visual>
      <origin rpy="0.0 -0.0 -2.895241248266249" xyz="0.0 0.0 0.021970784136799894" />
      <geometry>
        <mesh filename="meshes/link_5.obj" />
      </geometry>
      <material name="Blue" />
    </visual>
    <collision>
      <origin rpy="0.0 -0.0 -2.895241248266249" xyz="0.0 0.0 0.021970784136799894" />
      <geometry>
        <mesh filename="meshes/link_5.stl" />
      </geometry>
    </collision>
  </link>
  
  <joint name="lbr_iiwa_joint_6" type="revolute">
    <parent link="lbr_iiwa_link_5" />
    <child link="lbr_iiwa_link_6" />
    <origin rpy="1.5707963267948966 0.3456397056008846 -2.895241248266249" xyz="-0.0320573450546284 0.12748535517486215 0.23747078413679987" />
    <axis xyz="0 0 1" />
    <limit effort="300" lower="-2.09439510239" upper="2.09439510239" velocity="10" />
    <dynamics damping="0.5" />
  </joint>
  <link name="lbr_iiwa_link_6">
    <inertial>
      <origin rpy="0.0 -0.0 0.3456397056008846" xyz="-0.0002032791715473893 0.0005645153482545953 -0.13105413327854037" />
      <mass value="1.8" />
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.0036" iyz="0" izz="0.0047" />
    </inertial>
    <visual>
      <origin rpy="0.0 -0.0 0.3456397056008846" xyz="0.0 0.0 -0.13145413327854039" />
      <geometry>
        <mesh filename="meshes/link_6.obj" />
      </geometry>
      <material name="Orange" />
    </visual>
    <collision>
      <origin rpy="0.0 -0.0 0.3456397056008846" xyz="0.0 0.0 -0.13145413327854039" />
      <geometry>
        <mesh filename="meshes/link_6.stl" />
      </geometry>
    </collision>
  </link>
  
  <joint name="lbr_iiwa_joint_7" type="revolute">
    <parent link="lbr_iiwa_link_6" />
    <child link="lbr_iiwa_link_7" />
    <origin rpy="1.5707963267948966 0.18296800933123336 -2.7959529479889085" xyz="-0.012205831454888412 0.033896139688305044 -0.13145413327854039" />
    <axis xyz="0 0 1" />
    <limit effort="300" lower="-3.05432619099" upper="3.05432619099" velocity="10" />
    <dynamics damping="0.5" />
  </joint>
  <link name="lbr_iiwa_link_7">
    <inertial>
      <origin rpy="0.0 -0.0 0.18296800933123336" xyz="0.0 0.0 0.06497319598862215" />
      <mass value="0.3" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
    <visual>
      <origin rpy="0.0 -0.0 0.18296800933123336" xyz="0.0 0.0 0.04497319598862215" />
      <geometry>
        <mesh filename="meshes/link_7.obj" />
      </geometry>
      <material name="Grey" />
    </visual>
    <collision>
      <origin rpy="0.0 -0.0 0.18296800933123336" xyz="0.0 0.0 0.04497319598862215" />
      <geometry>
        <mesh filename="meshes/link_7.stl" />
      </geometry>
    </collision>
  </link>
  
</robot>
<!-- re-framed from tests/data/reference/urdf/iiwa.urdf by scripts/make_reframed_robots.py -->
