<launch>
  <!-- The EKF (robot_localization's job): odometry/filtered and odom -> base_footprint. -->
  <!-- the parameter file, e.g. $(find carolo_bringup)/config/ekf.yaml (the deployed one) -->
  <arg name="config"/>
  <arg name="node_name" default="ekf_se"/>
  <arg name="use_control" default="true"/>
  <arg name="publish_tf" default="true"/>
  <arg name="frequency" default="50"/>
  <arg name="output_topic" default="odometry/filtered"/>
  <node pkg="carolo_localization" type="ekf_node" name="$(arg node_name)" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="use_control" value="$(arg use_control)"/>
    <param name="publish_tf" value="$(arg publish_tf)"/>
    <param name="frequency" value="$(arg frequency)"/>
    <remap from="odometry/filtered" to="$(arg output_topic)"/>
  </node>
</launch>
