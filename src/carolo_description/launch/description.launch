<launch>
  <!-- robot_description from the xacro and one robot config; robot_state_publisher builds the tf tree -->
  <arg name="robot_config" default="$(find carolo_description)/config/arlobot.yaml"/>
  <!-- the robot config on the parameter server: the planner takes its drive limits from /robot/drive -->
  <rosparam command="load" file="$(arg robot_config)" ns="robot"/>
  <param name="robot_description"
         command="$(find carolo_description)/scripts/robot_xacro $(find carolo_description)/urdf/arlobot.urdf.xacro config:=$(arg robot_config)"/>
  <!-- Hz of the wheels' moving transforms. Noetic's robot_state_publisher asks the master for the
       deprecated tf_prefix on every publish (three XML-RPC calls), so at 10x real time 50 Hz kept the
       master busier than any sensor; the wheels only matter to rviz. -->
  <arg name="joint_tf_rate" default="10.0"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="$(arg joint_tf_rate)"/>
  </node>
</launch>
