<library path="lib/libcarolo_teb_planner">
  <class name="carolo_teb_planner/TebLocalPlannerROS" type="carolo_teb_planner::TebLocalPlannerROS"
         base_class_type="carolo_nav_core::BaseLocalPlanner">
    <description>Timed elastic band local planner (teb_local_planner's parameters), optimised with ceres.</description>
  </class>
</library>
