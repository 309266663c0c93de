<launch>
  <!-- The whole system in closed loop (thesis §3.6): simulator, description, EKF, shadow filter,
       road detection, markfreespace, the navigator with a global (dynamic + obstacle + inflation)
       and a local (obstacle + inflation) costmap, and the PoseFinder sending goals ahead on the road. -->
  <arg name="scenario" default="default"/>
  <arg name="robot_config" default="$(find carolo_description)/config/arlobot.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="seed" default="0"/>
  <arg name="rviz" default="false"/>
  <arg name="record" default=""/>                  <!-- a bag file path: record the run there -->
  <arg name="duration" default="0"/>
  <arg name="config_dir" default="$(find carolo_bringup)/config"/>
  <arg name="slam" default="false"/>                <!-- carolo_slam on RoadPointCloud2: map, map -> odom -->
  <arg name="max_vel_x" default=""/>                <!-- overrides TebLocalPlannerROS/max_vel_x (the speed sweep) -->

  <include file="$(find carolo_sim)/launch/sim.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="robot_config" value="$(arg robot_config)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="oracle" value="false"/>
    <arg name="odom_tf" value="none"/>
    <arg name="duration" value="$(arg duration)"/>
  </include>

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
  </node>

  <include if="$(arg slam)" file="$(find carolo_slam)/launch/slam.launch">
    <arg name="config" value="$(arg config_dir)/slam.yaml"/>
  </include>

  <node if="$(eval record != '')" pkg="rosbag" type="record" name="record"
        args="-O $(arg record) /clock /tf /tf_static scan scan_filtered encoder_odom imu/data odometry/filtered cmd_vel roadDetection/road NavPointData points RoadPointCloud2 slam/pose map move_base/GlobalPlanner/plan move_base/TebLocalPlannerROS/local_plan move_base/TebLocalPlannerROS/speed_limit move_base/goal ground_truth/odom ground_truth/contacts"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find carolo_bringup)/rviz/sim_nav.rviz"/>
</launch>
