<launch>
  <!-- Road detection's ground-truth evaluation: every road against the simulator's true markings
       (needs ground_truth/odom and the scenario parameter the simulator sets). -->
  <arg name="output" default=""/>   <!-- JSON summary file (empty: log only) -->
  <node pkg="carolo_eval" type="road_evaluation" name="road_evaluation" output="screen">
    <param name="output" value="$(arg output)"/>
  </node>
</launch>
