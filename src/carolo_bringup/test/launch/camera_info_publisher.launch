<launch>
  <!-- test_camera_info_publisher: the node alone, in wall time, on a calibration file of the test's -->
  <arg name="file"/>
  <param name="use_sim_time" value="false"/>
  <node pkg="carolo_bringup" type="camera_info_publisher" name="camera_info_publisher" required="true">
    <param name="file" value="$(arg file)"/>
  </node>
</launch>
