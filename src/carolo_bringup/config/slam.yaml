# carolo_slam (graph SLAM on markfreespace's RoadPointCloud2: lidar + road-marking points), with
# cartographer's parameter names where the meaning is the same. Documented in carolo_slam/README.md.
map_frame: map
odom_frame: odom
published_frame: base_footprint
transform_publish_period_sec: 0.025   # 40 Hz map -> odom
map_publish_period_sec: 1.0
lookup_transform_timeout_sec: 0.2
min_z: -0.2
max_z: 0.5
marking_max_z: 0.05   # markfreespace puts the marking points at z = 0, the lidar's at its height (0.136 m)
min_range: 0.1
max_range: 5.0
voxel_filter_size: 0.05
max_matching_points: 400
min_matching_points: 20
observed_margin: 0.01
submaps: {resolution: 0.025, likelihood_sigma: 0.03, num_range_data: 60}
motion_filter: {max_distance_meters: 0.1, max_angle_radians: 0.1, max_time_seconds: 5.0}
# Tracking follows the (scale-calibrated) odometry closely: chained scan matching walks, the EKF's odometry is
# good locally (carolo_slam/README.md, "Accuracy").
ceres_scan_matcher: {occupied_space_weight: 1.0, translation_weight: 200.0, rotation_weight: 10.0, max_num_iterations: 15}
min_match_score: 0.35
max_correction_distance: 0.3
max_correction_angle: 0.25
relocalize_after_poor_scans: 10
constraint_builder:
  min_score: 0.55
  linear_search_window: 1.0
  angular_search_window: 0.35
  ambiguity_distance: 0.3
  ambiguity_ratio: 0.93
  min_overlap: 0.8
  max_constraint_distance: 1.5
  node_stride: 3
  max_candidates: 2
  max_constraints_per_submap: 8
  loop_closure_translation_weight: 30.0
  loop_closure_rotation_weight: 50.0
coverage_radius: 0.6
covered_nodes_before_localization: 60
# Lidar matches against this lap's finished submaps (metres of travel back) calibrate the odometry's scale.
finished_submap_matches: 2
finished_submap_min_overlap: 0.2
finished_submap_min_gap: 10
finished_submap_markings: false
finished_submap_min_degeneracy: 0.2
scale_calibration: {gain: 0.1, min_lever: 1.0}
# The odometry edges hold the trajectory's shape; the insertion constraints only tie the submaps to their nodes.
optimization: {local_slam_pose_translation_weight: 1.0, local_slam_pose_rotation_weight: 3.0, odometry_translation_weight: 300.0, odometry_rotation_weight: 100.0, huber_scale: 10.0}
optimize_every_n_nodes: 10
map_min_hits: 2
localization_only: false
map_file: ""
