<launch>
  <!-- The PoseFinder with a parameter file, e.g.
       config:=$(find carolo_bringup)/config/posefinder.yaml (the deployed configuration). -->
  <arg name="config"/>
  <node pkg="posefinder" type="posefinder" name="posefinder" output="screen">
    <rosparam command="load" file="$(arg config)"/>
  </node>
</launch>
