# The thesis's move_base configuration (original-stack.md) for carolo_navigation's move_base node.
# Load into the node's private namespace: <rosparam file="..." command="load" ns="move_base"/>
# (or as below the <node>). Frames: rolling windows in odom, robot base_footprint.
base_global_planner: carolo_global_planner/GlobalPlanner
base_local_planner: carolo_teb_planner/TebLocalPlannerROS
planner_frequency: 1.0
controller_frequency: 5.0
planner_patience: 5.0
controller_patience: 15.0
recovery_behavior_enabled: true
recovery_behaviors:
  - {name: reset_dynamic_layer, type: carolo_navigation/ResetLayerRecovery}
  - {name: clear_costmaps, type: carolo_navigation/ClearCostmapRecovery}
reset_dynamic_layer:
  service: global_costmap/dynamic_layer/reset
clear_costmaps:
  affected_maps: both

GlobalPlanner:
  use_dijkstra: false
  use_quadratic: true
  use_grid_path: true
  neutral_cost: 50
  cost_factor: 1.0
  lethal_cost: 253
  allow_unknown: true
  default_tolerance: 1.0
  outline_map: false
  orientation_mode: 1
  orientation_window_size: 2

TebLocalPlannerROS:
  odom_topic: odometry/filtered
  max_global_plan_lookahead_dist: 2.0
  global_plan_viapoint_sep: 0.5
  weight_viapoint: 5.0
  dt_ref: 0.3
  dt_hysteresis: 0.1
  max_vel_x: 0.7
  max_vel_x_backwards: 0.2
  max_vel_theta: 0.3
  acc_lim_x: 0.5
  acc_lim_theta: 0.3
  min_turning_radius: 0.0
  footprint_model: {type: point}
  min_obstacle_dist: 0.25
  inflation_dist: 0.6
  weight_obstacle: 200
  weight_kinematics_nh: 1000
  weight_kinematics_forward_drive: 900
  xy_goal_tolerance: 0.2
  yaw_goal_tolerance: 0.2
  no_inner_iterations: 5
  no_outer_iterations: 4

# expected_update_rate (s) on the scan sources: the 10 Hz lidar is stale after 0.5 s (5 scans) and
# the navigator then brakes to a stop within acc_lim_x/acc_lim_theta until scans arrive again.
global_costmap:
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
  plugins:
    - {name: obstacle_layer, type: "carolo_costmap::ObstacleLayer"}
    - {name: inflation_layer, type: "carolo_costmap::InflationLayer"}
  obstacle_layer:
    observation_sources: scan
    scan: {topic: scan_filtered, data_type: LaserScan, marking: true, clearing: true, inf_is_valid: true,
           obstacle_range: 3.5, raytrace_range: 4.5, min_obstacle_height: -1.0, max_obstacle_height: 2.0,
           expected_update_rate: 0.5}
  inflation_layer: {inflation_radius: 0.05, cost_scaling_factor: 10.0}

local_costmap:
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
  plugins:
    - {name: obstacle_layer, type: "carolo_costmap::ObstacleLayer"}
    - {name: inflation_layer, type: "carolo_costmap::InflationLayer"}
  obstacle_layer:
    observation_sources: scan
    scan: {topic: scan_filtered, data_type: LaserScan, marking: true, clearing: true, inf_is_valid: true,
           obstacle_range: 3.5, raytrace_range: 4.5, min_obstacle_height: -1.0, max_obstacle_height: 2.0,
           expected_update_rate: 0.5}
  inflation_layer: {inflation_radius: 0.05, cost_scaling_factor: 10.0}
