<launch>
  <!-- A standalone costmap: publishes ~costmap/costmap, ~costmap/costmap_updates, ~costmap/footprint. -->
  <arg name="config" default="$(find carolo_costmap)/config/costmap_node.yaml"/>
  <node pkg="carolo_costmap" type="costmap_node" name="costmap_node" output="screen">
    <rosparam command="load" file="$(arg config)"/>
  </node>
</launch>
