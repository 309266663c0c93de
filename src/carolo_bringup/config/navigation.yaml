# move_base (carolo_navigation) for the closed loop: the thesis's configuration (original-stack.md)
# with the global costmap's dynamic layer and the road markings from markfreespace, and turn-rate
# limits that let the robot take the 1.55 m right-lane hairpin at speed.
base_global_planner: carolo_global_planner/GlobalPlanner
base_local_planner: carolo_teb_planner/TebLocalPlannerROS
planner_frequency: 2.0
controller_frequency: 10.0
planner_patience: 3.0
controller_patience: 5.0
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
  # 4.0: at 1.2 m/s the band must hold the whole lane change past an obstacle (about 2.9 m at
  # max_lateral_acc); with 2.5 it began straight and turned late, and the robot stood in front of the
  # first obstacle of `tight` (issue 14, README).
  max_global_plan_lookahead_dist: 4.0
  global_plan_viapoint_sep: 0.3
  weight_viapoint: 10.0
  dt_ref: 0.3
  dt_hysteresis: 0.1
  # robot_drive names the robot config's drive section (carolo_description loads the config at /robot):
  # its limits fill the ones unset here and bound the ones set. max_vel_x 0.9, below the ArloBot's 1.2:
  # at 1.2 CI failed two closed-loop laps (tight: the robot turned round after a swerve in a curve;
  # camera_dark: rms offset 0.05), see README issue 14; remove it to drive at the robot's top speed. The
  # speed profile slows for bends and to stop by the goal (the end of the road seen).
  robot_drive: /robot/drive
  max_vel_x: 0.9
  max_lateral_acc: 1.0
  curvature_window: 1.2
  speed_profile_horizon: 6.0
  # From the pose a command is planned from to the robot moving on it: the drive's response 0.03 s
  # (cmd_vel against the true turn rate in a bag), half a control period 0.05 s, the pose's age. Without
  # it the robot weaved across its lane at 1.2 m/s; 0.15 weaved less, 0.10 least (issue 14, README).
  control_delay: 0.1
  max_vel_x_backwards: 0.2
  max_vel_theta: 1.2
  acc_lim_x: 0.5
  acc_lim_theta: 1.5
  min_turning_radius: 0.0
  footprint_model: {type: point}
  min_obstacle_dist: 0.35
  inflation_dist: 0.6
  weight_obstacle: 200
  weight_kinematics_nh: 1000
  weight_kinematics_forward_drive: 900
  xy_goal_tolerance: 0.2
  yaw_goal_tolerance: 0.2
  no_inner_iterations: 5
  no_outer_iterations: 4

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
  # The thesis (§5.6) set 0.1, smaller than the robot (0.2245 m), so that jittering markings never
  # swallow the robot's own cell. With 0.1 the plan squeezed through the 0.3 m gap between a
  # lane-centred obstacle and the border marking; the TEB, keeping min_obstacle_dist, could not
  # follow it and the robot stopped in front of the obstacle. 0.15 fixed that but an obstacle 0.12 m
  # off-centre (a 0.42 m gap) still made the robot swerve late and leave the road; 0.22 closed every
  # gap but also the detected lane in the hairpin (the robot stalled there). 0.18 plus the inflation
  # below (a near-lethal cost across any gap narrower than the robot) overtakes on the left in all.
  robot_radius: 0.18
  plugins:
    - {name: dynamic_layer, type: "dynamic_cost_layer::DynamicCostLayer"}
    - {name: obstacle_layer, type: "carolo_costmap::ObstacleLayer"}
    - {name: inflation_layer, type: "carolo_costmap::InflationLayer"}
  dynamic_layer: {point_topic: points}
  obstacle_layer:
    observation_sources: scan road
    scan: {topic: scan_filtered, data_type: LaserScan, marking: true, clearing: true, inf_is_valid: true,
           obstacle_range: 3.5, raytrace_range: 4.5, min_obstacle_height: -1.0, max_obstacle_height: 2.0,
           expected_update_rate: 0.5}
    road: {topic: NavPointData, data_type: PointCloud2, marking: true, clearing: false,
           obstacle_range: 4.5, min_obstacle_height: -1.0, max_obstacle_height: 2.0}
  inflation_layer: {inflation_radius: 0.4, cost_scaling_factor: 5.0}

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
    observation_sources: scan road
    scan: {topic: scan_filtered, data_type: LaserScan, marking: true, clearing: true, inf_is_valid: true,
           obstacle_range: 3.5, raytrace_range: 4.5, min_obstacle_height: -1.0, max_obstacle_height: 2.0,
           expected_update_rate: 0.5}
    road: {topic: NavPointData, data_type: PointCloud2, marking: true, clearing: false,
           obstacle_range: 4.5, min_obstacle_height: -1.0, max_obstacle_height: 2.0}
  inflation_layer: {inflation_radius: 0.05, cost_scaling_factor: 10.0}
