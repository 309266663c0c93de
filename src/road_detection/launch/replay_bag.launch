<launch>
  <!-- Road detection on a recorded bag; the recorded roads come out on roadDetection/road_recorded. -->
  <arg name="bag"/>
  <arg name="config"/>                      <!-- road_detection's parameter file -->
  <arg name="rate" default="0.5"/>
  <param name="use_sim_time" value="true"/>
  <include file="$(find road_detection)/launch/road_detection.launch">
    <arg name="config" value="$(arg config)"/>
  </include>
  <node pkg="rosbag" type="play" name="play" required="true" args="--clock -d 3 -r $(arg rate) $(arg bag)">
    <remap from="roadDetection/road" to="roadDetection/road_recorded"/>
  </node>
</launch>
