<launch>
  <!-- The navigation stack without the simulator, one definition for sim_nav.launch (the closed loop
       in sim time) and robot.launch (the vehicle, wall time): the EKF, the shadow filter, road detection
       (with its found/attempts record), markfreespace, the navigator with a global (dynamic + obstacle +
       inflation) and a local (obstacle + inflation) costmap, the PoseFinder sending goals ahead on the
       road, and optionally carolo_slam. It sets no use_sim_time: the including file decides the clock.
       Its nodes use the interface's relative topic names (scan, camera/image_raw, imu/data, ...); an
       including file remaps them with <remap> before the <include>. -->
  <arg name="config_dir" default="$(find carolo_bringup)/config"/>
  <arg name="slam" default="false"/>                <!-- carolo_slam on RoadPointCloud2: map, map -> odom -->
  <arg name="max_vel_x" default=""/>                <!-- overrides TebLocalPlannerROS/max_vel_x (the speed sweep) -->

  <node pkg="carolo_localization" type="ekf_node" name="ekf_se" output="screen">
    <rosparam command="load" file="$(arg config_dir)/ekf.yaml"/>
  </node>

  <node pkg="carolo_filters" type="scan_shadow_filter" name="scan_shadow_filter" output="screen">
    <rosparam command="load" file="$(arg config_dir)/scan_shadow_filter.yaml"/>
  </node>

  <node pkg="road_detection" type="road_detection" name="road_detection" output="screen">
    <rosparam command="load" file="$(arg config_dir)/road_detection.yaml"/>
  </node>
  <node pkg="road_detection" type="road_record_evaluation" name="road_record_evaluation"/>

  <node pkg="markfreespace" type="markfreespace" name="markfreespace" output="screen">
    <rosparam command="load" file="$(arg config_dir)/markfreespace.yaml"/>
  </node>

  <node pkg="carolo_navigation" type="move_base" name="move_base" output="screen">
    <rosparam command="load" file="$(arg config_dir)/navigation.yaml"/>
    <param if="$(eval max_vel_x != '')" name="TebLocalPlannerROS/max_vel_x" value="$(arg max_vel_x)" type="double"/>
  </node>

  <node pkg="posefinder" type="posefinder" name="posefinder" output="screen">
    <rosparam command="load" file="$(arg config_dir)/posefinder.yaml"/>
    <remap from="scan" to="scan_filtered"/>
  </node>

  <include if="$(arg slam)" file="$(find carolo_slam)/launch/slam.launch">
    <arg name="config" value="$(arg config_dir)/slam.yaml"/>
  </include>
</launch>
