<launch>
  <!-- markfreespace with a parameter file, e.g.
       config:=$(find carolo_bringup)/config/markfreespace.yaml (the deployed configuration). -->
  <arg name="config"/>
  <node pkg="markfreespace" type="markfreespace" name="markfreespace" output="screen">
    <rosparam command="load" file="$(arg config)"/>
  </node>
</launch>
