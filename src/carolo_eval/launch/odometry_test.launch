<launch>
  <!-- The thesis's odometry test: simulator + oracle driver, the EKF with cmd_vel control input
       (publishes odom -> base_footprint) and a second EKF without it, for comparison. -->
  <arg name="scenario" default="default"/>
  <arg name="real_time_factor" default="2.0"/>  <!-- headroom on 2 cores: at "as fast as possible" the oracle and EKFs starve -->
  <arg name="seed" default="0"/>
  <arg name="oracle_speed" default="0.7"/>
  <include file="$(find carolo_sim)/launch/sim.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="oracle_speed" value="$(arg oracle_speed)"/>
    <arg name="odom_tf" value="none"/>
    <arg name="camera" value="false"/>
  </include>
  <include file="$(find carolo_localization)/launch/ekf.launch">
    <arg name="config" value="$(find carolo_bringup)/config/ekf.yaml"/>
  </include>
  <include file="$(find carolo_localization)/launch/ekf.launch">
    <arg name="config" value="$(find carolo_bringup)/config/ekf.yaml"/>
    <arg name="node_name" value="ekf_no_control"/>
    <arg name="use_control" value="false"/>
    <arg name="publish_tf" value="false"/>
    <arg name="output_topic" value="odometry/filtered_no_control"/>
  </include>
</launch>
