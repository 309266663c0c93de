<library path="lib/libcarolo_costmap_layers">
  <class type="carolo_costmap::ObstacleLayer" base_class_type="carolo_costmap::Layer">
    <description>Marks obstacles from LaserScan / PointCloud2 sources and clears free space by raytracing.</description>
  </class>
  <class type="carolo_costmap::InflationLayer" base_class_type="carolo_costmap::Layer">
    <description>Inflates lethal cells with costmap_2d's exponential decay.</description>
  </class>
</library>
