# A standalone rolling costmap like the thesis' local costmap (odom, base_footprint, 9 x 9 m, 0.05 m).
costmap:
  global_frame: odom
  robot_base_frame: base_footprint
  update_frequency: 5.0
  publish_frequency: 2.0
  transform_tolerance: 0.3
  rolling_window: true
  width: 9.0
  height: 9.0
  resolution: 0.05
  track_unknown_space: true
  robot_radius: 0.1
  footprint_padding: 0.0
  plugins:
    - {name: obstacle_layer, type: "carolo_costmap::ObstacleLayer"}
    - {name: inflation_layer, type: "carolo_costmap::InflationLayer"}
  obstacle_layer:
    observation_sources: scan road
    scan:
      topic: scan_filtered
      data_type: LaserScan
      marking: true
      clearing: true
      inf_is_valid: true
      obstacle_range: 3.5
      raytrace_range: 4.5
      min_obstacle_height: -1.0
      max_obstacle_height: 2.0
    road:
      topic: NavPointData
      data_type: PointCloud2
      marking: true
      clearing: true
      obstacle_range: 3.5
      raytrace_range: 4.5
      min_obstacle_height: -1.0
      max_obstacle_height: 2.0
  inflation_layer:
    inflation_radius: 0.05
    cost_scaling_factor: 10.0
