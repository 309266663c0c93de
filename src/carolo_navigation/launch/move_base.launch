<launch>
  <!-- The navigator node. config (required): the parameter file, e.g. the deployed
       $(find carolo_bringup)/config/navigation.yaml. Required rather than defaulted: a default would make
       this package depend on carolo_bringup, which depends on every node package (a cycle). -->
  <arg name="config"/>
  <!-- the robot config (drive limits at /robot/drive for TebLocalPlannerROS/robot_drive); empty: already
       loaded, e.g. by carolo_description's description.launch -->
  <arg name="robot_config" default=""/>
  <rosparam if="$(eval robot_config != '')" command="load" file="$(arg robot_config)" ns="robot"/>
  <!-- empty: the including file decides the clock (carolo_sim's sim.launch sets sim time; a vehicle's
       bringup wall time); true/false sets /use_sim_time here -->
  <arg name="use_sim_time" default=""/>
  <param if="$(eval use_sim_time != '')" name="use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="carolo_navigation" type="move_base" name="move_base" output="screen">
    <rosparam file="$(arg config)" command="load"/>
  </node>
</launch>
