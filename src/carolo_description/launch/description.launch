<launch>
  <!-- robot_description from the xacro and one robot config; robot_state_publisher builds the tf tree -->
  <arg name="robot_config" default="$(find carolo_description)/config/arlobot.yaml"/>
  <param name="robot_description"
         command="$(find carolo_description)/scripts/robot_xacro $(find carolo_description)/urdf/arlobot.urdf.xacro config:=$(arg robot_config)"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="50.0"/>
  </node>
</launch>
