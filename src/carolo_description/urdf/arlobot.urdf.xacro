<?xml version="1.0"?>
<!-- ArloBot: geometry from one per-robot config file (arg config). -->
<robot name="arlobot" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="config" default="$(find carolo_description)/config/arlobot.yaml"/>
  <xacro:property name="cfg" value="${load_yaml('$(arg config)')}"/>
  <xacro:property name="g" value="${cfg['geometry']}"/>

  <xacro:macro name="inertia_cylinder" params="m r h">
    <inertial>
      <mass value="${m}"/>
      <inertia ixx="${m*(3*r*r+h*h)/12}" ixy="0" ixz="0" iyy="${m*(3*r*r+h*h)/12}" iyz="0" izz="${m*r*r/2}"/>
    </inertial>
  </xacro:macro>
  <xacro:macro name="small_inertia">
    <inertial>
      <mass value="0.01"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
    </inertial>
  </xacro:macro>

  <material name="dark"><color rgba="0.2 0.2 0.22 1"/></material>
  <material name="black"><color rgba="0.05 0.05 0.05 1"/></material>
  <material name="blue"><color rgba="0.1 0.2 0.8 1"/></material>

  <link name="base_footprint"/>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 ${g['base_z']}" rpy="0 0 0"/>
  </joint>

  <link name="base_link">
    <visual>
      <origin xyz="0 0 ${g['base_height']/2}"/>
      <geometry><cylinder radius="${g['base_radius']}" length="${g['base_height']}"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 ${g['base_height']/2}"/>
      <geometry><cylinder radius="${g['base_radius']}" length="${g['base_height']}"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 ${g['base_height']/2}"/>
      <mass value="${g['base_mass']}"/>
      <inertia ixx="${g['base_mass']*(3*g['base_radius']**2+g['base_height']**2)/12}" ixy="0" ixz="0"
               iyy="${g['base_mass']*(3*g['base_radius']**2+g['base_height']**2)/12}" iyz="0"
               izz="${g['base_mass']*g['base_radius']**2/2}"/>
    </inertial>
  </link>

  <xacro:macro name="wheel" params="side sign">
    <link name="${side}_wheel_link">
      <visual>
        <origin rpy="${pi/2} 0 0"/>
        <geometry><cylinder radius="${g['wheel_radius']}" length="${g['wheel_width']}"/></geometry>
        <material name="black"/>
      </visual>
      <collision>
        <origin rpy="${pi/2} 0 0"/>
        <geometry><cylinder radius="${g['wheel_radius']}" length="${g['wheel_width']}"/></geometry>
      </collision>
      <xacro:inertia_cylinder m="${g['wheel_mass']}" r="${g['wheel_radius']}" h="${g['wheel_width']}"/>
    </link>
    <joint name="${side}_wheel_joint" type="continuous">
      <parent link="base_link"/>
      <child link="${side}_wheel_link"/>
      <origin xyz="0 ${sign*g['wheel_separation']/2} ${g['wheel_radius']-g['base_z']}"/>
      <axis xyz="0 1 0"/>
    </joint>
  </xacro:macro>
  <xacro:wheel side="left" sign="1"/>
  <xacro:wheel side="right" sign="-1"/>

  <xacro:macro name="caster" params="name x">
    <link name="${name}_caster_link">
      <visual><geometry><sphere radius="${g['caster_radius']}"/></geometry><material name="black"/></visual>
      <collision><geometry><sphere radius="${g['caster_radius']}"/></geometry></collision>
      <xacro:small_inertia/>
    </link>
    <joint name="${name}_caster_joint" type="fixed">
      <parent link="base_link"/>
      <child link="${name}_caster_link"/>
      <origin xyz="${x} 0 ${g['caster_radius']-g['base_z']}"/>
    </joint>
  </xacro:macro>
  <xacro:caster name="front" x="${g['caster_x']}"/>
  <xacro:caster name="rear" x="${-g['caster_x']}"/>

  <link name="hokuyo_link">
    <visual><geometry><box size="0.05 0.05 0.07"/></geometry><material name="blue"/></visual>
    <xacro:small_inertia/>
  </link>
  <joint name="hokuyo_joint" type="fixed">
    <parent link="base_link"/>
    <child link="hokuyo_link"/>
    <origin xyz="${g['lidar_x']} 0 ${g['lidar_z']}"/>
  </joint>

  <link name="camera_link">
    <visual><geometry><box size="0.03 0.08 0.03"/></geometry><material name="blue"/></visual>
    <xacro:small_inertia/>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="base_link"/>
    <child link="camera_link"/>
    <origin xyz="${g['camera_x']} 0 ${g['camera_height']-g['base_z']}" rpy="0 ${g['camera_pitch']} 0"/>
  </joint>
  <!-- REP 103 optical frame: z forward along the optical axis, x right, y down -->
  <link name="camera_optical_frame"><xacro:small_inertia/></link>
  <joint name="camera_optical_joint" type="fixed">
    <parent link="camera_link"/>
    <child link="camera_optical_frame"/>
    <origin xyz="0 0 0" rpy="${-pi/2} 0 ${-pi/2}"/>
  </joint>

  <link name="imu_link"><xacro:small_inertia/></link>
  <joint name="imu_joint" type="fixed">
    <parent link="base_link"/>
    <child link="imu_link"/>
    <origin xyz="${g['imu_x']} 0 ${g['imu_z']}"/>
  </joint>
</robot>
