#ifndef CAROLO_SLAM_SCAN_MATCHER_H_
#define CAROLO_SLAM_SCAN_MATCHER_H_

#include "carolo_slam/pose2d.h"
#include "carolo_slam/submap_grid.h"

#include <Eigen/Core>

#include <vector>

namespace carolo_slam {

/** Mean likelihood of the points (robot frame) placed at pose in the grid (nearest cell); in [0, 1]. */
double scoreAt(const FloatGrid& grid, const std::vector<Eigen::Vector2d>& points, const Pose2D& pose);

/** Keeps one point per voxel_size square cell (the first seen), then at most max_points spread evenly. */
std::vector<Eigen::Vector2d> voxelFilter(const std::vector<Eigen::Vector2d>& points, double voxel_size,
                                         size_t max_points);

struct CeresMatcherOptions {
  double occupied_space_weight = 1.0;  // weight of the likelihood term (for the mean over the points)
  double translation_weight = 2.0;     // pull towards the prior's translation, 1/m
  double rotation_weight = 1.0;        // pull towards the prior's heading, 1/rad
  int max_num_iterations = 15;
};

struct MatchResult {
  Pose2D pose;
  double score = 0.0;  // mean likelihood of the points at pose (bicubic), in [0, 1]
  // Information of the likelihood term alone (J^T J at pose, x/y/theta): its translational eigenvalue ratio
  // tells a self-similar scene (a straight, where only the prior holds the pose along the road).
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  double degeneracy = 0.0;  // smallest / largest eigenvalue of the translational information, in [0, 1]
};

/**
 * Refines a pose by least squares on the likelihood field (bicubic interpolation, analytic Jacobian),
 * pulled towards a prior pose, as cartographer's CeresScanMatcher2D.
 */
class CeresScanMatcher {
 public:
  explicit CeresScanMatcher(const CeresMatcherOptions& options) : options_(options) {}
  MatchResult match(const FloatGrid& grid, const std::vector<Eigen::Vector2d>& points, const Pose2D& initial,
                    const Pose2D& prior) const;

 private:
  CeresMatcherOptions options_;
};

struct CorrelativeMatcherOptions {
  double linear_search_window = 1.0;    // m, each side of the initial pose
  double angular_search_window = 0.35;  // rad, each side
  int coarse_pool_factor = 4;           // coarse step = pool factor * grid resolution
  double min_score = 0.55;              // best fine score needed
  double ambiguity_distance = 0.3;      // m: candidates farther apart than this are different places
  double ambiguity_ratio = 0.93;        // a different place scoring >= ratio * best makes the match ambiguous
  double min_overlap = 0.5;             // fraction of the points that must fall where the submap has looked
  double unobserved_score = 0.5;        // score of a point where the submap has not looked
  size_t max_points = 250;
};

struct SearchResult {
  bool found = false;
  bool ambiguous = false;
  Pose2D pose;
  double score = 0.0;
  double runner_up_score = 0.0;  // best score of a clearly different pose
};

/**
 * Exhaustive search over a window of poses, coarse (max-pooled grid, big steps) then fine around the best
 * coarse candidates. Used for loop closure and relocalisation, where the prior can be off by more than the
 * basin of the Ceres matcher. A match is refused when a clearly different pose scores almost as well
 * (dashed centre line, long straights).
 */
class CorrelativeScanMatcher {
 public:
  explicit CorrelativeScanMatcher(const CorrelativeMatcherOptions& options) : options_(options) {}
  /** grid must have its coarse layer built (SubmapGrid::buildCoarse). */
  SearchResult search(const SubmapGrid& grid, const std::vector<Eigen::Vector2d>& points, const Pose2D& initial) const;

 private:
  CorrelativeMatcherOptions options_;
};

}  // namespace carolo_slam

#endif  // CAROLO_SLAM_SCAN_MATCHER_H_
