<launch>
  <!-- The navigator with the thesis's configuration; override with config:=<yaml>. -->
  <arg name="config" default="$(find carolo_navigation)/config/navigation.yaml"/>
  <arg name="use_sim_time" default="true"/>
  <param name="use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="carolo_navigation" type="move_base" name="move_base" output="screen">
    <rosparam file="$(arg config)" command="load"/>
  </node>
</launch>
