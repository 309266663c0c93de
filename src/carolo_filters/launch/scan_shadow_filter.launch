<launch>
  <arg name="scan" default="scan"/>
  <arg name="scan_filtered" default="scan_filtered"/>
  <node pkg="carolo_filters" type="scan_shadow_filter" name="scan_shadow_filter" output="screen">
    <rosparam command="load" file="$(find carolo_filters)/config/scan_shadow_filter.yaml"/>
    <remap from="scan" to="$(arg scan)"/>
    <remap from="scan_filtered" to="$(arg scan_filtered)"/>
  </node>
</launch>
