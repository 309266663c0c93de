<launch>
  <!-- Road detection on the camera: roadDetection/road plus each stage's output under ~ -->
  <!-- the parameter file, e.g. $(find carolo_bringup)/config/road_detection.yaml (the deployed one) -->
  <arg name="config"/>
  <arg name="record_csv" default=""/>      <!-- road_record_evaluation CSV (empty: log only) -->
  <arg name="launch_prefix" default=""/>   <!-- of road_detection (profilers, gdb) -->

  <node pkg="road_detection" type="road_detection" name="road_detection" output="screen"
        launch-prefix="$(arg launch_prefix)">
    <rosparam command="load" file="$(arg config)"/>
  </node>
  <node pkg="road_detection" type="road_record_evaluation" name="road_record_evaluation" output="screen">
    <param name="csv" value="$(arg record_csv)"/>
  </node>
</launch>
