<launch>
  <!-- A short oracle run with road detection, recorded for a replay check (scripts/replay_check). -->
  <arg name="bag"/>
  <arg name="scenario" default="default"/>
  <arg name="duration" default="8"/>
  <include file="$(find carolo_sim)/launch/sim.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="real_time_factor" value="1.0"/>
    <arg name="duration" value="$(arg duration)"/>
    <arg name="odom_tf" value="sim"/>
  </include>
  <include file="$(find road_detection)/launch/road_detection.launch">
    <arg name="config" value="$(find carolo_bringup)/config/road_detection.yaml"/>
  </include>
  <node pkg="rosbag" type="record" name="record" args="-O $(arg bag) camera/image_raw camera/camera_info /tf /tf_static encoder_odom roadDetection/road"/>
</launch>
