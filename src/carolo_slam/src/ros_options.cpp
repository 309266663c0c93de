// Reading SlamOptions and the frame settings from a node's private parameters (slam_node, slam_offline).

#include "carolo_slam/ros_options.h"

#include <carolo_params/params.h>

#include <cmath>

namespace carolo_slam {

SlamOptions readOptions(const ros::NodeHandle& pnh) {
  using carolo_params::read;
  using carolo_params::readInRange;
  SlamOptions o;
  o.resolution = readInRange(pnh, "submaps/resolution", o.resolution, 0.005, 0.2);
  o.likelihood_sigma = readInRange(pnh, "submaps/likelihood_sigma", o.likelihood_sigma, o.resolution, 0.5);
  o.num_range_data = readInRange(pnh, "submaps/num_range_data", o.num_range_data, 4, 10000);
  o.min_range = readInRange(pnh, "min_range", o.min_range, 0.0, 100.0);
  o.max_range = readInRange(pnh, "max_range", o.max_range, o.min_range, 100.0);
  o.voxel_filter_size = readInRange(pnh, "voxel_filter_size", o.voxel_filter_size, 0.0, 1.0);
  o.max_matching_points = readInRange(pnh, "max_matching_points", o.max_matching_points, 10, 100000);
  o.min_matching_points = readInRange(pnh, "min_matching_points", o.min_matching_points, 1, 100000);
  o.observed_margin = readInRange(pnh, "observed_margin", o.observed_margin, 0.0, 1.0);
  o.motion_filter_max_distance =
      readInRange(pnh, "motion_filter/max_distance_meters", o.motion_filter_max_distance, 0.0, 10.0);
  o.motion_filter_max_angle = readInRange(pnh, "motion_filter/max_angle_radians", o.motion_filter_max_angle, 0.0, M_PI);
  o.motion_filter_max_time = readInRange(pnh, "motion_filter/max_time_seconds", o.motion_filter_max_time, 0.0, 3600.0);
  auto& ceres = o.ceres_scan_matcher;
  ceres.occupied_space_weight =
      readInRange(pnh, "ceres_scan_matcher/occupied_space_weight", ceres.occupied_space_weight, 1e-6, 1e6);
  ceres.translation_weight =
      readInRange(pnh, "ceres_scan_matcher/translation_weight", ceres.translation_weight, 0.0, 1e6);
  ceres.rotation_weight = readInRange(pnh, "ceres_scan_matcher/rotation_weight", ceres.rotation_weight, 0.0, 1e6);
  ceres.max_num_iterations =
      readInRange(pnh, "ceres_scan_matcher/max_num_iterations", ceres.max_num_iterations, 1, 1000);
  o.loose_translation_weight =
      readInRange(pnh, "ceres_scan_matcher/loose_translation_weight", o.loose_translation_weight, 0.0, 1e6);
  o.loose_rotation_weight =
      readInRange(pnh, "ceres_scan_matcher/loose_rotation_weight", o.loose_rotation_weight, 0.0, 1e6);
  o.min_match_score = readInRange(pnh, "min_match_score", o.min_match_score, 0.0, 1.0);
  o.max_correction_distance = readInRange(pnh, "max_correction_distance", o.max_correction_distance, 0.0, 100.0);
  o.max_correction_angle = readInRange(pnh, "max_correction_angle", o.max_correction_angle, 0.0, M_PI);
  o.relocalize_after_poor_scans =
      readInRange(pnh, "relocalize_after_poor_scans", o.relocalize_after_poor_scans, 0, 100000);
  auto& cb = o.constraint_builder;
  cb.min_score = readInRange(pnh, "constraint_builder/min_score", cb.min_score, 0.0, 1.0);
  cb.linear_search_window =
      readInRange(pnh, "constraint_builder/linear_search_window", cb.linear_search_window, 0.0, 10.0);
  cb.angular_search_window =
      readInRange(pnh, "constraint_builder/angular_search_window", cb.angular_search_window, 0.0, M_PI);
  cb.coarse_pool_factor = readInRange(pnh, "constraint_builder/coarse_pool_factor", cb.coarse_pool_factor, 1, 16);
  cb.ambiguity_distance = readInRange(pnh, "constraint_builder/ambiguity_distance", cb.ambiguity_distance, 0.0, 10.0);
  cb.ambiguity_ratio = readInRange(pnh, "constraint_builder/ambiguity_ratio", cb.ambiguity_ratio, 0.0, 1.0);
  cb.max_points = static_cast<size_t>(
      readInRange(pnh, "constraint_builder/max_points", static_cast<int>(cb.max_points), 10, 100000));
  o.loop_closure_max_distance =
      readInRange(pnh, "constraint_builder/max_constraint_distance", o.loop_closure_max_distance, 0.0, 100.0);
  o.loop_closure_max_angle =
      readInRange(pnh, "constraint_builder/max_constraint_angle", o.loop_closure_max_angle, 0.0, M_PI);
  o.loop_closure_node_stride =
      readInRange(pnh, "constraint_builder/node_stride", o.loop_closure_node_stride, 0, 100000);
  o.max_loop_candidates = readInRange(pnh, "constraint_builder/max_candidates", o.max_loop_candidates, 0, 100);
  o.max_loop_constraints_per_submap =
      readInRange(pnh, "constraint_builder/max_constraints_per_submap", o.max_loop_constraints_per_submap, 0, 100000);
  o.loop_closure_translation_weight = readInRange(pnh, "constraint_builder/loop_closure_translation_weight",
                                                  o.loop_closure_translation_weight, 1e-6, 1e6);
  o.loop_closure_rotation_weight =
      readInRange(pnh, "constraint_builder/loop_closure_rotation_weight", o.loop_closure_rotation_weight, 1e-6, 1e6);
  o.loop_closure_min_overlap = readInRange(pnh, "constraint_builder/min_overlap", o.loop_closure_min_overlap, 0.0, 1.0);
  cb.min_overlap = readInRange(pnh, "constraint_builder/min_search_overlap", cb.min_overlap, 0.0, 1.0);
  cb.unobserved_score = readInRange(pnh, "constraint_builder/unobserved_score", cb.unobserved_score, 0.0, 1.0);
  o.coverage_radius = readInRange(pnh, "coverage_radius", o.coverage_radius, 0.0, 100.0);
  o.coverage_max_angle = readInRange(pnh, "coverage_max_angle", o.coverage_max_angle, 0.0, M_PI);
  o.covered_nodes_before_localization =
      readInRange(pnh, "covered_nodes_before_localization", o.covered_nodes_before_localization, 1, 1000000);
  o.intra_submap_translation_weight =
      readInRange(pnh, "optimization/local_slam_pose_translation_weight", o.intra_submap_translation_weight, 1e-6, 1e6);
  o.intra_submap_rotation_weight =
      readInRange(pnh, "optimization/local_slam_pose_rotation_weight", o.intra_submap_rotation_weight, 1e-6, 1e6);
  o.odometry_translation_weight =
      readInRange(pnh, "optimization/odometry_translation_weight", o.odometry_translation_weight, 1e-6, 1e6);
  o.odometry_rotation_weight =
      readInRange(pnh, "optimization/odometry_rotation_weight", o.odometry_rotation_weight, 1e-6, 1e6);
  o.optimization.huber_scale = readInRange(pnh, "optimization/huber_scale", o.optimization.huber_scale, 1e-6, 1e6);
  o.optimization.max_num_iterations =
      readInRange(pnh, "optimization/max_num_iterations", o.optimization.max_num_iterations, 1, 10000);
  o.optimization.estimate_odometry_scale =
      read<bool>(pnh, "optimization/estimate_odometry_scale", o.optimization.estimate_odometry_scale);
  o.optimization.odometry_scale_prior_weight = readInRange(pnh, "optimization/odometry_scale_prior_weight",
                                                           o.optimization.odometry_scale_prior_weight, 1e-6, 1e6);
  o.submap_rebuild_tolerance = readInRange(pnh, "submaps/rebuild_tolerance", o.submap_rebuild_tolerance, 0.0, 1.0);
  o.finished_submap_matches = readInRange(pnh, "finished_submap_matches", o.finished_submap_matches, 0, 100);
  o.finished_submap_min_overlap =
      readInRange(pnh, "finished_submap_min_overlap", o.finished_submap_min_overlap, 0.0, 1.0);
  o.finished_submap_min_points =
      readInRange(pnh, "finished_submap_min_points", o.finished_submap_min_points, 1, 100000);
  o.finished_submap_markings = read<bool>(pnh, "finished_submap_markings", o.finished_submap_markings);
  o.finished_submap_min_degeneracy =
      readInRange(pnh, "finished_submap_min_degeneracy", o.finished_submap_min_degeneracy, 0.0, 1.0);
  o.scale_calibration_gain = readInRange(pnh, "scale_calibration/gain", o.scale_calibration_gain, 0.0, 1.0);
  o.scale_calibration_min_lever =
      readInRange(pnh, "scale_calibration/min_lever", o.scale_calibration_min_lever, 0.0, 100.0);
  o.scale_calibration_max_innovation =
      readInRange(pnh, "scale_calibration/max_innovation", o.scale_calibration_max_innovation, 0.0, 1.0);
  o.finished_submap_min_gap = readInRange(pnh, "finished_submap_min_gap", o.finished_submap_min_gap, 0, 100000);
  o.optimize_every_n_nodes = readInRange(pnh, "optimize_every_n_nodes", o.optimize_every_n_nodes, 1, 1000000);
  o.map_min_hits = readInRange(pnh, "map_min_hits", o.map_min_hits, 1, 65535);
  return o;
}

FrameSettings readFrameSettings(const ros::NodeHandle& pnh) {
  using carolo_params::read;
  using carolo_params::readInRange;
  FrameSettings f;
  f.map_frame = read<std::string>(pnh, "map_frame", f.map_frame);
  f.odom_frame = read<std::string>(pnh, "odom_frame", f.odom_frame);
  f.published_frame = read<std::string>(pnh, "published_frame", f.published_frame);
  f.min_z = readInRange(pnh, "min_z", f.min_z, -100.0, 100.0);
  f.max_z = readInRange(pnh, "max_z", f.max_z, f.min_z, 100.0);
  if (pnh.hasParam("marking_max_z")) f.marking_max_z = readInRange(pnh, "marking_max_z", 0.0, f.min_z, f.max_z);
  return f;
}

}  // namespace carolo_slam
