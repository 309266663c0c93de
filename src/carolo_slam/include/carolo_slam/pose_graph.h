#ifndef CAROLO_SLAM_POSE_GRAPH_H_
#define CAROLO_SLAM_POSE_GRAPH_H_

#include "carolo_slam/pose2d.h"

#include <vector>

namespace carolo_slam {

/** A measured relative pose between two graph vertices. */
struct Constraint {
  enum class Kind { kIntraSubmap, kLoopClosure, kOdometry };
  Kind kind = Kind::kIntraSubmap;
  // kIntraSubmap / kLoopClosure: from = submap index, to = node index; kOdometry: both node indices.
  int from = 0;
  int to = 0;
  Pose2D relative;  // pose of `to` in the frame of `from`
  double translation_weight = 1.0;
  double rotation_weight = 1.0;
};

/** The variables and constraints of one optimisation (a snapshot of the SLAM graph). */
struct PoseGraphProblem {
  std::vector<Pose2D> submap_poses;
  std::vector<Pose2D> node_poses;
  std::vector<Constraint> constraints;
  // Odometry constraints measure translation in the odometry's units: their translation is multiplied by this
  // factor (wheel radius errors make the odometry a scaled copy of the path). Estimated when
  // PoseGraphOptions::estimate_odometry_scale is set, else held.
  double odometry_scale = 1.0;
};

struct PoseGraphOptions {
  double huber_scale = 10.0;  // robust loss on loop closures (weighted residual units: 10 = 0.33 m at weight 30)
  int max_num_iterations = 30;
  bool estimate_odometry_scale = false;
  // 1 / standard deviation of the odometry scale around 1 (keeps it defined where nothing else observes it)
  double odometry_scale_prior_weight = 10.0;
};

/** Summary of one optimisation. */
struct OptimizationSummary {
  bool converged = false;
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  double odometry_scale = 1.0;
};

/** Sparse least squares over all submap and node poses (Ceres); submap 0 is held fixed (the map's anchor). */
OptimizationSummary optimizePoseGraph(const PoseGraphOptions& options, PoseGraphProblem* problem);

}  // namespace carolo_slam

#endif  // CAROLO_SLAM_POSE_GRAPH_H_
