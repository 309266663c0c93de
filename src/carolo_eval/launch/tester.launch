<launch>
  <!-- The ground-truth tester beside a running simulation (use_sim_time is set by the simulation). -->
  <arg name="output" default=""/>          <!-- metrics JSON file, written every period and on shutdown -->
  <arg name="robot_width" default="0.449"/>
  <node pkg="carolo_eval" type="tester" name="tester" output="screen">
    <param name="output" value="$(arg output)"/>
    <param name="robot_width" value="$(arg robot_width)"/>
  </node>
</launch>
