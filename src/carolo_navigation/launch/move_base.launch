<launch>
  <!-- The navigator node. config (required): the parameter file, e.g. the deployed
       $(find carolo_bringup)/config/navigation.yaml. Required rather than defaulted: a default would make
       this package depend on carolo_bringup, which depends on every node package (a cycle). -->
  <arg name="config"/>
  <!-- the robot config (drive limits at /robot/drive for TebLocalPlannerROS/robot_drive); empty: already
       loaded, e.g. by carolo_description's description.launch -->
  <arg name="robot_config" default=""/>
  <rosparam if="$(eval robot_config != '')" command="load" file="$(arg robot_config)" ns="robot"/>
  <arg name="use_sim_time" default="true"/>
  <param name="use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="carolo_navigation" type="move_base" name="move_base" output="screen">
    <rosparam file="$(arg config)" command="load"/>
  </node>
</launch>
