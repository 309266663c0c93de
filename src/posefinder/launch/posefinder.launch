<launch>
  <!-- The PoseFinder with its parameters (override with config:=...). -->
  <arg name="config" default="$(find posefinder)/config/posefinder.yaml"/>
  <node pkg="posefinder" type="posefinder" name="posefinder" output="screen">
    <rosparam command="load" file="$(arg config)"/>
  </node>
</launch>
