<library path="lib/libcarolo_global_planner">
  <class name="carolo_global_planner/GlobalPlanner" type="carolo_global_planner::GlobalPlanner"
         base_class_type="carolo_nav_core::BaseGlobalPlanner">
    <description>A* / Dijkstra over the full cost of the global costmap (global_planner's parameters).</description>
  </class>
</library>
