<launch>
  <!-- The simulator (carolo_sim/launch/sim.launch: simulator, camera renderer, description, oracle)
       with the odometry tf of your choice: ekf (the default: carolo_localization's EKF with the
       deployed config/ekf.yaml publishes odom -> base_footprint), sim (the simulator does, from wheel
       odometry) or none (another node does). -->
  <arg name="scenario" default="default"/>
  <arg name="robot_config" default="$(find carolo_description)/config/arlobot.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="seed" default="0"/>
  <arg name="oracle" default="true"/>
  <arg name="oracle_speed" default="0.7"/>
  <arg name="odom_tf" default="ekf"/>
  <arg name="camera" default="true"/>
  <arg name="camera_renderer" default="camera_renderer"/>
  <arg name="rviz" default="false"/>
  <arg name="duration" default="0"/>
  <arg name="sim_prefix" default=""/>
  <arg name="config_dir" default="$(find carolo_bringup)/config"/>

  <include file="$(find carolo_sim)/launch/sim.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="robot_config" value="$(arg robot_config)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="oracle" value="$(arg oracle)"/>
    <arg name="oracle_speed" value="$(arg oracle_speed)"/>
    <arg name="odom_tf" value="$(eval 'sim' if odom_tf == 'sim' else 'none')"/>
    <arg name="camera" value="$(arg camera)"/>
    <arg name="camera_renderer" value="$(arg camera_renderer)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="duration" value="$(arg duration)"/>
    <arg name="sim_prefix" value="$(arg sim_prefix)"/>
  </include>

  <include if="$(eval odom_tf == 'ekf')" file="$(find carolo_localization)/launch/ekf.launch">
    <arg name="config" value="$(arg config_dir)/ekf.yaml"/>
  </include>
</launch>
