<launch>
  <!-- carolo_slam: subscribes RoadPointCloud2 and tf (odom -> base_footprint); publishes map, map -> odom,
       slam/pose, slam/status; service slam/save_map. The configuration is deployed in carolo_bringup. -->
  <arg name="config" doc="parameter YAML (the deployed one: carolo_bringup/config/slam.yaml)"/>
  <arg name="cloud_topic" default="RoadPointCloud2"/>
  <node pkg="carolo_slam" type="slam_node" name="carolo_slam" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <remap from="RoadPointCloud2" to="$(arg cloud_topic)"/>
  </node>
</launch>
