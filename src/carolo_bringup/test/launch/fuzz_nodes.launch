<launch>
  <!-- The nodes the fuzz test (test_fuzz_inputs.py) feeds, in wall time, without the simulator: the
       description's fixed frames; the test publishes a static odom -> base_footprint (the EKF's tf is off);
       the test publishes markfreespace's and the PoseFinder's inputs on fuzz/..., apart from the
       nodes' own outputs. -->
  <arg name="config_dir" default="$(find carolo_bringup)/config"/>
  <param name="use_sim_time" value="false"/>
  <include file="$(find carolo_description)/launch/description.launch"/>

  <node pkg="carolo_localization" type="ekf_node" name="ekf_se" output="screen">
    <rosparam command="load" file="$(arg config_dir)/ekf.yaml"/>
    <param name="publish_tf" value="false"/>
  </node>
  <node pkg="carolo_filters" type="scan_shadow_filter" name="scan_shadow_filter" output="screen">
    <rosparam command="load" file="$(arg config_dir)/scan_shadow_filter.yaml"/>
  </node>
  <node pkg="road_detection" type="road_detection" name="road_detection" output="screen">
    <rosparam command="load" file="$(arg config_dir)/road_detection.yaml"/>
  </node>
  <node pkg="markfreespace" type="markfreespace" name="markfreespace" output="screen">
    <rosparam command="load" file="$(arg config_dir)/markfreespace.yaml"/>
    <remap from="roadDetection/road" to="fuzz/road"/>
    <remap from="scan_filtered" to="fuzz/scan_filtered"/>
  </node>
  <node pkg="posefinder" type="posefinder" name="posefinder" output="screen">
    <rosparam command="load" file="$(arg config_dir)/posefinder.yaml"/>
    <remap from="roadDetection/road" to="fuzz/road"/>
    <remap from="scan" to="fuzz/scan_filtered"/>
  </node>
</launch>
