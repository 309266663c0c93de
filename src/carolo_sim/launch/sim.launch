<launch>
  <!-- The simulator, the robot description and (optionally) the oracle driver. The stack's bringup
       (carolo_bringup/launch/sim.launch) adds the EKF; tests of single nodes include this file. -->
  <arg name="scenario" default="default"/>          <!-- a shipped scenario name or a scenario file path -->
  <arg name="robot_config" default="$(find carolo_description)/config/arlobot.yaml"/>
  <arg name="real_time_factor" default="1.0"/>     <!-- 0 = as fast as possible -->
  <arg name="seed" default="0"/>
  <arg name="oracle" default="true"/>              <!-- drive with the ground-truth pure pursuit -->
  <arg name="oracle_speed" default="0.7"/>
  <arg name="odom_tf" default="sim"/>              <!-- sim: the simulator publishes odom->base_footprint from wheel odometry; none: another node does (the EKF) -->
  <arg name="camera" default="true"/>
  <arg name="camera_renderer" default="camera_renderer"/>  <!-- camera_renderer (C++) or camera_renderer_py -->
  <arg name="rviz" default="false"/>
  <arg name="duration" default="0"/>               <!-- s of sim time, 0 = run until shut down -->
  <arg name="sim_prefix" default=""/>              <!-- launch-prefix of the simulator (gdb, profilers) -->

  <param name="use_sim_time" value="true"/>
  <include file="$(find carolo_description)/launch/description.launch">
    <arg name="robot_config" value="$(arg robot_config)"/>
  </include>

  <node pkg="carolo_sim" type="simulator" name="simulator" output="screen" required="true"
        launch-prefix="$(arg sim_prefix)">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot_config" value="$(arg robot_config)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="camera_enabled" value="$(arg camera)"/>
    <param name="duration" value="$(arg duration)"/>
    <param name="publish_odom_tf" value="$(eval odom_tf == 'sim')"/>
    <rosparam command="load" file="$(find carolo_sim)/config/simulator.yaml"/>
  </node>

  <!-- renders a frame per camera trigger of the simulator, in its own process (a second core);
       camera_renderer_py is the Python reference implementation of the same frames. Its time is each
       trigger's exposure stamp, so it does not receive /clock (a socket write per tick saved). -->
  <node if="$(arg camera)" pkg="carolo_sim" type="$(arg camera_renderer)" name="camera_renderer" required="true">
    <remap from="/clock" to="camera_renderer/unused_clock"/>
  </node>

  <node if="$(arg oracle)" pkg="carolo_sim" type="oracle_driver" name="oracle_driver">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="speed" value="$(arg oracle_speed)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find carolo_sim)/rviz/sim.rviz"/>
</launch>
