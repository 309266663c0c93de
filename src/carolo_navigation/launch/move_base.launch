<launch>
  <!-- The navigator node. config (required): the parameter file, e.g. the deployed
       $(find carolo_bringup)/config/navigation.yaml. Required rather than defaulted: a default would make
       this package depend on carolo_bringup, which depends on every node package (a cycle). -->
  <arg name="config"/>
  <arg name="use_sim_time" default="true"/>
  <param name="use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="carolo_navigation" type="move_base" name="move_base" output="screen">
    <rosparam file="$(arg config)" command="load"/>
  </node>
</launch>
