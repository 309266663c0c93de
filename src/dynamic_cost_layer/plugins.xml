<library path="lib/libdynamic_cost_layer">
  <class type="dynamic_cost_layer::DynamicCostLayer" base_class_type="carolo_costmap::Layer">
    <description>Paints per-point cost discs (channels InflationRadius, MaxCost, MinCost of a
      sensor_msgs/PointCloud) into the costmap; MaxCost 0 clears.</description>
  </class>
</library>
