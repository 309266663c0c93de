<launch>
  <!-- The whole system in closed loop (thesis §3.6), in sim time: the simulator with the description
       (carolo_sim's sim.launch) and the navigation stack (navigation_stack.launch, shared with the
       vehicle's robot.launch): EKF, shadow filter, road detection, markfreespace, the navigator, the
       PoseFinder, optionally SLAM; the recorder and rviz on request. -->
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

  <include file="$(find carolo_bringup)/launch/navigation_stack.launch">
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="slam" value="$(arg slam)"/>
    <arg name="max_vel_x" value="$(arg max_vel_x)"/>
  </include>

  <node if="$(eval record != '')" pkg="rosbag" type="record" name="record"
        args="-O $(arg record) /clock /tf /tf_static scan scan_filtered encoder_odom imu/data odometry/filtered cmd_vel roadDetection/road NavPointData points RoadPointCloud2 slam/pose map move_base/GlobalPlanner/plan move_base/TebLocalPlannerROS/local_plan move_base/TebLocalPlannerROS/speed_limit move_base/goal ground_truth/odom ground_truth/contacts"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find carolo_bringup)/rviz/sim_nav.rviz"/>
</launch>
