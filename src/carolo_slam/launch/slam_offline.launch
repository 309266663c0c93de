<launch>
  <!-- carolo_slam's core on a recorded bag (RoadPointCloud2 and tf), one cloud after the other as fast as
       one core runs it; writes the poses and the processing time to `output` (JSON). Ends with the bag. -->
  <arg name="bag" doc="the recorded bag (sim_nav.launch record:=...)"/>
  <arg name="output" doc="the JSON file to write"/>
  <arg name="config" doc="parameter YAML (the deployed one: carolo_bringup/config/slam.yaml)"/>
  <arg name="cloud_topic" default="/RoadPointCloud2"/>
  <arg name="end_time" default="0" doc="s: clouds stamped later are not used (0: the whole bag)"/>
  <arg name="map_output" default="" doc="base path: the final map as map_server's PGM + YAML (empty: none)"/>
  <node pkg="carolo_slam" type="slam_offline" name="slam_offline" output="screen" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <param name="bag" value="$(arg bag)"/>
    <param name="output" value="$(arg output)"/>
    <param name="cloud_topic" value="$(arg cloud_topic)"/>
    <param name="map_output" value="$(arg map_output)"/>
    <param name="end_time" value="$(arg end_time)" type="double"/>
  </node>
</launch>
