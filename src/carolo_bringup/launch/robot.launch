<launch>
  <!-- The navigation stack on the vehicle, in wall time: everything of sim_nav.launch except the
       simulator and the evaluation. The vehicle's drivers provide the interface of the README's
       "On the vehicle" (scan, camera/image_raw + camera/camera_info, imu/data, encoder_odom,
       joint_states) and consume cmd_vel; this file adds the description (robot_description,
       robot_state_publisher: base_footprint -> base_link -> sensor frames) and the stack.
       `rosrun carolo_bringup check_robot` checks the drivers' side before (and while) it runs. -->
  <arg name="robot_config" default="$(find carolo_description)/config/arlobot.yaml"/>  <!-- geometry (URDF), drive limits -->
  <arg name="config_dir" default="$(find carolo_bringup)/config"/>
  <!-- false: the vehicle's own bringup already loads robot_description and runs robot_state_publisher -->
  <arg name="description" default="true"/>
  <arg name="slam" default="false"/>
  <arg name="max_vel_x" default=""/>                <!-- overrides TebLocalPlannerROS/max_vel_x (start slow) -->
  <arg name="rviz" default="false"/>
  <!-- a calibration file (camera_calibration_parsers' YAML, camera_calibration's result): camera_info_publisher
       publishes camera_info from it per frame. Empty: the camera driver publishes camera_info itself.
       With a file, the driver's own camera_info must go elsewhere (remap it away from camera_info_topic). -->
  <arg name="camera_calibration" default=""/>
  <!-- the drivers' topics, when they differ from the interface's names -->
  <arg name="scan_topic" default="scan"/>
  <arg name="image_topic" default="camera/image_raw"/>
  <arg name="camera_info_topic" default="camera/camera_info"/>
  <arg name="imu_topic" default="imu/data"/>
  <arg name="odom_topic" default="encoder_odom"/>
  <arg name="joint_states_topic" default="joint_states"/>
  <arg name="cmd_vel_topic" default="cmd_vel"/>

  <!-- set, not left unset: a master that ran a simulation before keeps use_sim_time true, and every
       node would wait for a /clock that never comes -->
  <param name="use_sim_time" value="false"/>

  <!-- launch-scope remaps reach every node below, those of the included files too -->
  <remap from="scan" to="$(arg scan_topic)"/>
  <remap from="camera/image_raw" to="$(arg image_topic)"/>
  <remap from="camera/camera_info" to="$(arg camera_info_topic)"/>
  <remap from="imu/data" to="$(arg imu_topic)"/>
  <remap from="encoder_odom" to="$(arg odom_topic)"/>
  <remap from="joint_states" to="$(arg joint_states_topic)"/>
  <remap from="cmd_vel" to="$(arg cmd_vel_topic)"/>

  <include if="$(arg description)" file="$(find carolo_description)/launch/description.launch">
    <arg name="robot_config" value="$(arg robot_config)"/>
  </include>
  <!-- the planner's drive limits (/robot/drive) come from the robot config even without the description -->
  <rosparam unless="$(arg description)" command="load" file="$(arg robot_config)" ns="robot"/>

  <node if="$(eval camera_calibration != '')" pkg="carolo_bringup" type="camera_info_publisher"
        name="camera_info_publisher">
    <param name="file" value="$(arg camera_calibration)"/>
  </node>

  <include file="$(find carolo_bringup)/launch/navigation_stack.launch">
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="slam" value="$(arg slam)"/>
    <arg name="max_vel_x" value="$(arg max_vel_x)"/>
  </include>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find carolo_bringup)/rviz/sim_nav.rviz"/>
</launch>
