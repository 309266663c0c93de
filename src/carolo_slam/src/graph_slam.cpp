#include "carolo_slam/graph_slam.h"

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace carolo_slam {

namespace {

std::vector<Eigen::Vector2d> transformPoints(const Pose2D& pose, const std::vector<Eigen::Vector2d>& points) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(pose * p);
  return out;
}

std::vector<Eigen::Vector2d> concatenate(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  std::vector<Eigen::Vector2d> out = a;
  out.insert(out.end(), b.begin(), b.end());
  return out;
}

std::vector<Eigen::Vector2d> thinEvenly(const std::vector<Eigen::Vector2d>& points, size_t count) {
  if (points.size() <= count) return points;
  std::vector<Eigen::Vector2d> thinned;
  const double step = static_cast<double>(points.size()) / static_cast<double>(std::max<size_t>(1, count));
  for (size_t i = 0; i < count; ++i) thinned.push_back(points[static_cast<size_t>(i * step)]);
  return thinned;
}

// Growth of the position variance per scan while the prior is kept (m^2, rad^2), capped at kMaxVariance.
constexpr double kPriorVarianceGrowth = 4e-4;
constexpr double kMaxVariance = 1.0;
constexpr double kMinVariance = 1e-4;

}  // namespace

GraphSlam::GraphSlam(const SlamOptions& options)
    : options_(options),
      tracking_matcher_(options.ceres_scan_matcher),
      refinement_matcher_([&] {
        // Refining a correlative match: the search result is the only prior, held loosely.
        CeresMatcherOptions refine = options.ceres_scan_matcher;
        refine.translation_weight = options.loose_translation_weight;
        refine.rotation_weight = options.loose_rotation_weight;
        return refine;
      }()),
      correlative_matcher_(options.constraint_builder) {}

Pose2D GraphSlam::mapToOdom() const {
  std::lock_guard<std::mutex> lock(tf_mutex_);
  return map_to_odom_;
}

void GraphSlam::setMapToOdom(const Pose2D& map_to_odom) {
  std::lock_guard<std::mutex> lock(tf_mutex_);
  map_to_odom_ = map_to_odom;
}

void GraphSlam::resetOdometry() {
  std::lock_guard<std::mutex> lock(mutex_);
  last_odometry_node_ = -1;
  have_last_node_ = false;
  have_frontend_pose_ = false;
}

double GraphSlam::odometryScale() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return odometry_scale_;
}

Pose2D GraphSlam::predictPose(const Pose2D& odom_pose) const {
  if (!have_frontend_pose_) return mapToOdom() * odom_pose;
  // Only the translation is scaled: the heading comes from the gyro, whose error is not a wheel's scale.
  Pose2D delta = frontend_odom_.inverse() * odom_pose;
  delta.x *= odometry_scale_;
  delta.y *= odometry_scale_;
  return frontend_pose_ * delta;
}

void GraphSlam::setInitialPose(const Pose2D& map_pose) {
  std::lock_guard<std::mutex> lock(mutex_);
  have_initial_pose_ = true;
  initial_pose_ = map_pose;
}

bool GraphSlam::loadMap(const OccupancyMap& map) {
  std::lock_guard<std::mutex> lock(mutex_);
  Submap submap;
  submap.grid = std::make_unique<SubmapGrid>(options_.resolution, options_.likelihood_sigma);
  const Pose2D origin(map.origin_x, map.origin_y, map.origin_yaw);
  int occupied = 0;
  for (int iy = 0; iy < map.height; ++iy) {
    for (int ix = 0; ix < map.width; ++ix) {
      if (map.data[static_cast<size_t>(iy) * map.width + ix] < 50) continue;
      submap.grid->insertHits(origin * Eigen::Vector2d((ix + 0.5) * map.resolution, (iy + 0.5) * map.resolution),
                              options_.map_min_hits);
      ++occupied;
    }
  }
  if (occupied == 0) return false;
  submap.grid->markAllObserved();
  submap.grid->buildCoarse(options_.constraint_builder.coarse_pool_factor);
  submap.occupied_cells = occupiedCells(*submap.grid, options_.map_min_hits);
  submap.finished = true;
  submaps_.clear();
  nodes_.clear();
  constraints_.clear();
  active_submaps_.clear();
  submaps_.push_back(std::move(submap));
  localization_only_ = true;
  mode_ = SlamMode::kLocalization;
  tracked_submap_ = reference_submap_ = 0;
  relocalize_next_ = true;
  relocalize_attempts_left_ = std::max(1, options_.relocalize_after_poor_scans);
  ++map_version_;
  return true;
}

std::vector<Eigen::Vector2d> GraphSlam::rangeFilter(const std::vector<Eigen::Vector2d>& points) const {
  std::vector<Eigen::Vector2d> kept;
  kept.reserve(points.size());
  const double min2 = options_.min_range * options_.min_range, max2 = options_.max_range * options_.max_range;
  for (const auto& p : points) {
    const double r2 = p.squaredNorm();
    if (std::isfinite(r2) && r2 >= min2 && r2 <= max2) kept.push_back(p);
  }
  return kept;
}

GraphSlam::MatchingPoints GraphSlam::matchingPoints(const std::vector<Eigen::Vector2d>& obstacles,
                                                    const std::vector<Eigen::Vector2d>& markings) const {
  const size_t max_points = static_cast<size_t>(options_.max_matching_points);
  MatchingPoints out{voxelFilter(obstacles, options_.voxel_filter_size, 0),
                     voxelFilter(markings, options_.voxel_filter_size, 0)};
  const size_t total = out.obstacles.size() + out.markings.size();
  if (total > max_points) {
    // Both kinds keep their share of the budget.
    const size_t marking_share = max_points * out.markings.size() / total;
    out.markings = thinEvenly(out.markings, marking_share);
    out.obstacles = thinEvenly(out.obstacles, max_points - marking_share);
  }
  return out;
}

std::vector<Eigen::Vector2d> GraphSlam::knownAreaPoints(const SubmapGrid& grid, const Pose2D& in_submap,
                                                        const MatchingPoints& points, double margin) {
  std::vector<Eigen::Vector2d> known;
  known.reserve(points.obstacles.size() + points.markings.size());
  // The test point is pushed outwards by the margin: the far edge of the observed area is itself made of noisy
  // points, and keeping only the points whose noise pulls them inside it biases the match backwards.
  const auto pushed = [&](const Eigen::Vector2d& p) {
    const double range = p.norm();
    return in_submap * (range > 0.0 ? Eigen::Vector2d(p * (1.0 + margin / range)) : p);
  };
  for (const auto& p : points.obstacles) {
    if (grid.observed(pushed(p))) known.push_back(p);
  }
  for (const auto& p : points.markings) {
    if (grid.markingObserved(pushed(p))) known.push_back(p);
  }
  return known;
}

int GraphSlam::createSubmap(const Pose2D& pose) {
  Submap submap;
  submap.pose = pose;
  submap.grid = std::make_unique<SubmapGrid>(options_.resolution, options_.likelihood_sigma);
  submaps_.push_back(std::move(submap));
  return static_cast<int>(submaps_.size()) - 1;
}

void GraphSlam::finishSubmap(int index) {
  Submap& submap = submaps_[index];
  submap.finished = true;
  submap.grid->buildCoarse(options_.constraint_builder.coarse_pool_factor);
  submap.occupied_cells = occupiedCells(*submap.grid, options_.map_min_hits);
}

std::vector<Eigen::Vector2d> GraphSlam::occupiedCells(const SubmapGrid& grid, int min_hits) {
  std::vector<Eigen::Vector2d> cells;
  for (int iy = 0; iy < grid.height(); ++iy) {
    for (int ix = 0; ix < grid.width(); ++ix) {
      if (grid.hits(ix, iy) >= min_hits) cells.push_back(grid.cellCenter(ix, iy));
    }
  }
  return cells;
}

int GraphSlam::nearestCoveringNode(const Pose2D& pose, double radius, bool old_only, int current_node) const {
  int best = -1;
  double best_distance = radius;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const Node& node = nodes_[i];
    if (old_only && current_node - static_cast<int>(i) <= options_.num_range_data) continue;
    const double distance = translationDistance(node.pose, pose);
    if (distance > best_distance || angleDistance(node.pose, pose) > options_.coverage_max_angle) continue;
    bool in_finished = false;
    for (int s : node.submaps) in_finished |= submaps_[s].finished;
    if (!in_finished) continue;
    best = static_cast<int>(i);
    best_distance = distance;
  }
  return best;
}

int GraphSlam::trackingSubmapFor(const Pose2D& pose) const {
  if (localization_only_) return 0;
  // Hysteresis: stay in localisation a little beyond the radius that switched to it.
  const int node = nearestCoveringNode(pose, 1.5 * options_.coverage_radius, false, 0);
  if (node < 0) return -1;
  // Of the node's (overlapping) finished submaps, the one in which it lies most centrally.
  int best = -1;
  double best_offset = std::numeric_limits<double>::max();
  for (int s : nodes_[node].submaps) {
    const Submap& submap = submaps_[s];
    if (!submap.finished) continue;
    const auto it = std::find(submap.nodes.begin(), submap.nodes.end(), node);
    const double offset = std::abs(static_cast<double>(it - submap.nodes.begin()) - 0.5 * submap.nodes.size());
    if (offset < best_offset) {
      best_offset = offset;
      best = s;
    }
  }
  return best;
}

void GraphSlam::switchToLocalization(int tracked_submap) {
  for (int s : active_submaps_) finishSubmap(s);
  active_submaps_.clear();
  mode_ = SlamMode::kLocalization;
  tracked_submap_ = reference_submap_ = tracked_submap;
  last_odometry_node_ = -1;
  covered_nodes_ = 0;
}

bool GraphSlam::relocalize(int submap_index, const std::vector<Eigen::Vector2d>& points, const Pose2D& around,
                           Pose2D* pose) {
  const Submap& submap = submaps_[submap_index];
  if (!submap.finished) return false;
  const Pose2D initial = submap.pose.inverse() * around;
  // Only where the submap has seen most of what the scan sees: elsewhere the few overlapping points fit
  // too many poses (the start of a straight seen from the curve before it).
  size_t overlapping = 0;
  for (const auto& p : points) overlapping += submap.grid->observed(initial * p);
  if (overlapping < options_.loop_closure_min_overlap * points.size()) return false;
  const SearchResult search = correlative_matcher_.search(*submap.grid, points, initial);
  if (!search.found) return false;
  std::vector<Eigen::Vector2d> matching;
  for (const auto& p : voxelFilter(points, options_.voxel_filter_size, options_.max_matching_points)) {
    if (submap.grid->observed(search.pose * p)) matching.push_back(p);
  }
  const MatchResult refined = refinement_matcher_.match(submap.grid->likelihood(), matching, search.pose, search.pose);
  *pose = submap.pose * (refined.score >= search.score ? refined.pose : search.pose);
  return true;
}

void GraphSlam::matchRecentFinishedSubmaps(int node_index, const MatchingPoints& all_points) {
  MatchingPoints matching_points = all_points;
  if (!options_.finished_submap_markings) matching_points.markings.clear();
  const Pose2D node_pose = nodes_[node_index].pose;
  int matched = 0;
  for (int s = static_cast<int>(submaps_.size()) - 1; s >= 0 && matched < options_.finished_submap_matches; --s) {
    const Submap& submap = submaps_[s];
    if (!submap.finished || submap.nodes.empty()) continue;
    if (node_index - submap.nodes.back() < options_.finished_submap_min_gap) continue;
    // Only this lap's recent submaps: older ones are the loop closer's.
    if (node_index - submap.nodes.back() > 2 * options_.num_range_data) break;
    const Pose2D start = submap.pose.inverse() * node_pose;
    const std::vector<Eigen::Vector2d> inside =
        knownAreaPoints(*submap.grid, start, matching_points, options_.observed_margin);
    const size_t total = matching_points.obstacles.size() + matching_points.markings.size();
    if (inside.size() <
        std::max<size_t>(options_.finished_submap_min_points, options_.finished_submap_min_overlap * total))
      continue;
    const MatchResult match = refinement_matcher_.match(submap.grid->likelihood(), inside, start, start);
    if (match.score < options_.min_match_score || match.degeneracy < options_.finished_submap_min_degeneracy ||
        translationDistance(match.pose, start) > options_.max_correction_distance ||
        angleDistance(match.pose, start) > options_.max_correction_angle)
      continue;
    ++matched;
    if (options_.scale_calibration_gain <= 0.0) continue;
    double mean_path = 0.0;
    for (int n : submap.nodes) mean_path += nodes_[n].path;
    const double lever = nodes_[node_index].path - mean_path / submap.nodes.size();
    if (lever < options_.scale_calibration_min_lever) continue;
    const double along = (start.inverse() * match.pose).x;
    // One match says little (a centimetre of noise over a metre or two of lever): its word is capped, so that a
    // wrong match among few points cannot throw the scale off.
    const double innovation = std::clamp(along / lever, -options_.scale_calibration_max_innovation,
                                         options_.scale_calibration_max_innovation);
    constexpr double kMaxScaleError = 0.2;
    // The first matches average (gain 1 / count), later ones follow with the configured gain.
    ++scale_calibration_matches_;
    const double gain = std::max(options_.scale_calibration_gain, 1.0 / scale_calibration_matches_);
    odometry_scale_ =
        std::clamp(odometry_scale_ * (1.0 + gain * innovation), 1.0 - kMaxScaleError, 1.0 + kMaxScaleError);
  }
}

bool GraphSlam::searchLoopClosures(int node_index, const std::vector<Eigen::Vector2d>& points, int* closed_submap,
                                   Pose2D* closed_pose) {
  const Node& node = nodes_[node_index];
  // Candidate submaps: finished, from well before this node, with a node near the current estimate.
  struct Candidate {
    int submap;
    double distance;
  };
  std::vector<Candidate> candidates;
  for (size_t s = 0; s < submaps_.size(); ++s) {
    const Submap& submap = submaps_[s];
    if (!submap.finished || submap.nodes.empty() ||
        submap.num_loop_constraints >= options_.max_loop_constraints_per_submap)
      continue;
    if (node_index - submap.nodes.back() <= options_.num_range_data) continue;
    double nearest = std::numeric_limits<double>::max();
    for (int n : submap.nodes) {
      if (angleDistance(nodes_[n].pose, node.pose) > options_.loop_closure_max_angle) continue;
      nearest = std::min(nearest, translationDistance(nodes_[n].pose, node.pose));
    }
    if (nearest <= options_.loop_closure_max_distance) candidates.push_back({static_cast<int>(s), nearest});
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  if (static_cast<int>(candidates.size()) > options_.max_loop_candidates)
    candidates.resize(options_.max_loop_candidates);
  bool closed = false;
  for (const auto& candidate : candidates) {
    Submap& submap = submaps_[candidate.submap];
    Pose2D matched;
    if (!relocalize(candidate.submap, points, node.pose, &matched)) continue;
    addConstraint(Constraint::Kind::kLoopClosure, candidate.submap, node_index, submap.pose.inverse() * matched);
    ++submap.num_loop_constraints;
    ++num_loop_closures_;
    optimization_pending_ = true;
    if (!closed) {
      *closed_submap = candidate.submap;
      *closed_pose = matched;
    }
    closed = true;
  }
  return closed;
}

void GraphSlam::addConstraint(Constraint::Kind kind, int from, int to, const Pose2D& relative) {
  Constraint constraint;
  constraint.kind = kind;
  constraint.from = from;
  constraint.to = to;
  constraint.relative = relative;
  // Each kind has its own weights: how far the optimiser may bend it against the others.
  switch (kind) {
    case Constraint::Kind::kIntraSubmap:
      constraint.translation_weight = options_.intra_submap_translation_weight;
      constraint.rotation_weight = options_.intra_submap_rotation_weight;
      break;
    case Constraint::Kind::kLoopClosure:
      constraint.translation_weight = options_.loop_closure_translation_weight;
      constraint.rotation_weight = options_.loop_closure_rotation_weight;
      break;
    case Constraint::Kind::kOdometry:
      constraint.translation_weight = options_.odometry_translation_weight;
      constraint.rotation_weight = options_.odometry_rotation_weight;
      break;
  }
  constraints_.push_back(constraint);
}

int GraphSlam::addNode(double stamp, const Pose2D& pose, const Pose2D& odom, const std::vector<Eigen::Vector2d>& points,
                       const std::vector<Eigen::Vector2d>& markings) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back({pose, odom, stamp, {}, {}, {}});
  for (const auto& p : points) nodes_.back().points.push_back(p.cast<float>());
  for (const auto& p : markings) nodes_.back().markings.push_back(p.cast<float>());
  if (id > 0) nodes_[id].path = nodes_[id - 1].path + translationDistance(nodes_[id - 1].pose, pose);
  if (last_odometry_node_ >= 0) {
    addConstraint(Constraint::Kind::kOdometry, last_odometry_node_, id,
                  nodes_[last_odometry_node_].odom.inverse() * odom);
  }
  if (link_submap_ >= 0) {
    // Leaving localisation: tie the new trajectory to the submap it was localised in.
    addConstraint(Constraint::Kind::kLoopClosure, link_submap_, id, submaps_[link_submap_].pose.inverse() * pose);
    link_submap_ = -1;
  }
  last_odometry_node_ = id;
  if (active_submaps_.empty() ||
      (active_submaps_.size() == 1 && submaps_[active_submaps_[0]].num_inserted >= options_.num_range_data / 2)) {
    active_submaps_.push_back(createSubmap(pose));
  }
  for (int s : active_submaps_) {
    Submap& submap = submaps_[s];
    const Pose2D in_submap = submap.pose.inverse() * pose;
    submap.grid->insert(transformPoints(in_submap, points), in_submap.translation(),
                        transformPoints(in_submap, markings));
    ++submap.num_inserted;
    submap.nodes.push_back(id);
    nodes_[id].submaps.push_back(s);
    addConstraint(Constraint::Kind::kIntraSubmap, s, id, in_submap);
  }
  if (submaps_[active_submaps_.front()].num_inserted >= options_.num_range_data) {
    finishSubmap(active_submaps_.front());
    active_submaps_.erase(active_submaps_.begin());
  }
  if (++nodes_since_optimization_ >= options_.optimize_every_n_nodes) {
    nodes_since_optimization_ = 0;
    optimization_pending_ = true;
  }
  ++map_version_;
  return id;
}

ScanResult GraphSlam::addScan(double stamp, const Pose2D& odom_pose, const std::vector<Eigen::Vector2d>& raw_points,
                              const std::vector<Eigen::Vector2d>& raw_markings) {
  std::lock_guard<std::mutex> lock(mutex_);
  ScanResult result;
  const std::vector<Eigen::Vector2d> obstacles = rangeFilter(raw_points);
  const std::vector<Eigen::Vector2d> markings = rangeFilter(raw_markings);
  // Both kinds together for the correlative search (loop closure, relocalisation) and the map.
  const std::vector<Eigen::Vector2d> points = concatenate(obstacles, markings);
  result.num_points = static_cast<int>(points.size());
  if (have_initial_pose_) {
    setMapToOdom(initial_pose_ * odom_pose.inverse());
    have_frontend_pose_ = false;
    have_initial_pose_ = false;
    relocalize_next_ = true;
    relocalize_attempts_left_ = std::max(1, options_.relocalize_after_poor_scans);
  }
  const Pose2D prior = predictPose(odom_pose);
  Pose2D pose = prior;
  const bool enough_points = result.num_points >= options_.min_matching_points;
  const MatchingPoints matching_points = matchingPoints(obstacles, markings);

  int target = -1;
  if (mode_ == SlamMode::kLocalization) {
    target = trackingSubmapFor(prior);
    if (target < 0) {
      // Left every finished submap: map again, tied to where localisation last was.
      mode_ = SlamMode::kMapping;
      link_submap_ = tracked_submap_;
      tracked_submap_ = -1;
      have_last_node_ = false;
    } else {
      tracked_submap_ = target;
    }
  }
  if (mode_ == SlamMode::kMapping && !active_submaps_.empty() && submaps_[active_submaps_.front()].num_inserted >= 3) {
    target = active_submaps_.front();
  }

  result.quality = "good";
  if (!enough_points) {
    result.quality = "too few points (" + std::to_string(result.num_points) + ")";
  } else if (target < 0) {
    result.quality = "no submap to match yet";
  } else {
    reference_submap_ = target;
    const Submap& submap = submaps_[target];
    bool relocalized = false;
    if (relocalize_next_ || (mode_ == SlamMode::kLocalization && options_.relocalize_after_poor_scans > 0 &&
                             poor_scans_ > 0 && poor_scans_ % options_.relocalize_after_poor_scans == 0)) {
      Pose2D found;
      if (relocalize(target, points, prior, &found)) {
        pose = found;
        relocalized = true;
        relocalize_next_ = false;
        result.relocalized = true;
      } else if (relocalize_next_ && --relocalize_attempts_left_ <= 0) {
        // The search costs tens of milliseconds: after an initial pose it is tried for a few scans only,
        // then tracking carries on from the given pose (and relocalises after poor scans as usual).
        relocalize_next_ = false;
      }
    }
    const Pose2D start = submap.pose.inverse() * pose;
    // Only points where the submap has looked before (see SubmapGrid::observed).
    const std::vector<Eigen::Vector2d> known_area_points =
        knownAreaPoints(*submap.grid, start, matching_points, options_.observed_margin);
    const MatchResult match = known_area_points.size() >= static_cast<size_t>(options_.min_matching_points)
                                  ? tracking_matcher_.match(submap.grid->likelihood(), known_area_points, start, start)
                                  : MatchResult();
    const Pose2D matched = submap.pose * match.pose;
    result.score = match.score;
    result.degeneracy = match.degeneracy;
    if (match.score < options_.min_match_score) {
      result.quality = "poor match (score " + std::to_string(match.score) + ")";
    } else if (!relocalized && (translationDistance(matched, prior) > options_.max_correction_distance ||
                                angleDistance(matched, prior) > options_.max_correction_angle)) {
      result.quality = "match jumps too far from the odometry prior";
    } else {
      pose = matched;
      result.matched = true;
      Eigen::Matrix3d information = match.information;
      information.diagonal() +=
          Eigen::Vector3d(options_.ceres_scan_matcher.translation_weight,
                          options_.ceres_scan_matcher.translation_weight, options_.ceres_scan_matcher.rotation_weight)
              .array()
              .square()
              .matrix();
      // Heuristic scale: a perfect match (score 1) gives the floor, a marginal one a few centimetres.
      last_covariance_ = information.inverse() * std::max(1e-3, 1.0 - match.score);
      for (int i = 0; i < 3; ++i)
        last_covariance_(i, i) = std::clamp(last_covariance_(i, i), kMinVariance, kMaxVariance);
    }
  }
  if (!result.matched) {
    pose = result.relocalized ? pose : prior;
    ++poor_scans_;
    for (int i = 0; i < 3; ++i)
      last_covariance_(i, i) = std::min(kMaxVariance, last_covariance_(i, i) + kPriorVarianceGrowth);
  } else {
    poor_scans_ = 0;
  }
  setMapToOdom(pose * odom_pose.inverse());

  if (mode_ == SlamMode::kMapping && !localization_only_) {
    // (a tolerance so that steps of exactly max_distance pass despite rounding)
    constexpr double kTolerance = 1e-9;
    const bool moved =
        !have_last_node_ ||
        translationDistance(odom_pose, last_node_odom_) >= options_.motion_filter_max_distance - kTolerance ||
        angleDistance(odom_pose, last_node_odom_) >= options_.motion_filter_max_angle - kTolerance ||
        stamp - last_node_stamp_ >= options_.motion_filter_max_time;
    if (moved && enough_points) {
      const int node = addNode(stamp, pose, odom_pose, obstacles, markings);
      if (options_.finished_submap_matches > 0) matchRecentFinishedSubmaps(node, matching_points);
      have_last_node_ = true;
      last_node_odom_ = odom_pose;
      last_node_stamp_ = stamp;
      result.node_added = true;
      int closed_submap = -1;
      const bool try_loop = options_.loop_closure_node_stride > 0 && node % options_.loop_closure_node_stride == 0;
      Pose2D closed_pose;
      if (try_loop && searchLoopClosures(node, points, &closed_submap, &closed_pose)) {
        result.loop_closed = true;
        // Localise in the closed submap from here on: the frontend takes the loop-closure pose, the
        // optimisation then bends the earlier trajectory onto it.
        pose = closed_pose;
        setMapToOdom(pose * odom_pose.inverse());
        switchToLocalization(closed_submap);
      } else {
        const bool covered = nearestCoveringNode(pose, options_.coverage_radius, true, node) >= 0;
        covered_nodes_ = covered ? covered_nodes_ + 1 : 0;
        if (covered_nodes_ >= options_.covered_nodes_before_localization) {
          const int tracked = trackingSubmapFor(pose);
          if (tracked >= 0) switchToLocalization(tracked);
        }
      }
    }
  }
  frontend_pose_ = pose;
  frontend_odom_ = odom_pose;
  have_frontend_pose_ = true;
  result.pose = pose;
  result.covariance = last_covariance_;
  result.mode = mode_;
  return result;
}

bool GraphSlam::optimizationPending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return optimization_pending_;
}

OptimizationSummary GraphSlam::runOptimization() {
  const auto start = std::chrono::steady_clock::now();
  PoseGraphProblem problem;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    optimization_pending_ = false;
    if (localization_only_ || submaps_.empty()) return {};
    for (const auto& s : submaps_) problem.submap_poses.push_back(s.pose);
    for (const auto& n : nodes_) problem.node_poses.push_back(n.pose);
    problem.constraints = constraints_;
    problem.odometry_scale = odometry_scale_;
  }
  const std::vector<Pose2D> before_submaps = problem.submap_poses;
  const OptimizationSummary summary = optimizePoseGraph(options_.optimization, &problem);
  std::lock_guard<std::mutex> lock(mutex_);
  const size_t num_submaps = problem.submap_poses.size(), num_nodes = problem.node_poses.size();
  // Submaps and nodes added while the solver ran move with the newest optimised submap.
  const Pose2D late_correction = problem.submap_poses.back() * before_submaps.back().inverse();
  const Pose2D reference_before = reference_submap_ >= 0 ? submaps_[reference_submap_].pose : Pose2D();
  std::vector<Pose2D> submaps_before, nodes_before;
  for (const auto& s : submaps_) submaps_before.push_back(s.pose);
  for (const auto& n : nodes_) nodes_before.push_back(n.pose);
  for (size_t i = 0; i < submaps_.size(); ++i) {
    submaps_[i].pose = i < num_submaps ? problem.submap_poses[i] : late_correction * submaps_[i].pose;
  }
  for (size_t i = 0; i < nodes_.size(); ++i) {
    nodes_[i].pose = i < num_nodes ? problem.node_poses[i] : late_correction * nodes_[i].pose;
  }
  if (reference_submap_ >= 0) {
    // The frontend's pose is relative to its reference submap: it moves with it.
    const Pose2D correction = submaps_[reference_submap_].pose * reference_before.inverse();
    setMapToOdom(correction * mapToOdom());
    frontend_pose_ = correction * frontend_pose_;
  }
  if (options_.optimization.estimate_odometry_scale) odometry_scale_ = problem.odometry_scale;
  rebuildMovedSubmaps(submaps_before, nodes_before);
  ++num_optimizations_;
  ++map_version_;
  last_optimization_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

void GraphSlam::rebuildMovedSubmaps(const std::vector<Pose2D>& submaps_before,
                                    const std::vector<Pose2D>& nodes_before) {
  for (size_t s = 0; s < submaps_.size(); ++s) {
    const Submap& submap = submaps_[s];
    if (!submap.grid || submap.nodes.empty()) continue;
    bool moved = false;
    for (int n : submap.nodes) {
      const Pose2D before = submaps_before[s].inverse() * nodes_before[n];
      const Pose2D after = submap.pose.inverse() * nodes_[n].pose;
      moved |= translationDistance(before, after) > options_.submap_rebuild_tolerance ||
               angleDistance(before, after) > options_.submap_rebuild_tolerance;
    }
    if (moved) rebuildSubmap(static_cast<int>(s));
  }
}

void GraphSlam::rebuildSubmap(int index) {
  Submap& submap = submaps_[index];
  submap.grid = std::make_unique<SubmapGrid>(options_.resolution, options_.likelihood_sigma);
  const auto placed = [](const Pose2D& pose, const std::vector<Eigen::Vector2f>& points) {
    std::vector<Eigen::Vector2d> out;
    out.reserve(points.size());
    for (const auto& p : points) out.push_back(pose * p.cast<double>());
    return out;
  };
  for (int n : submap.nodes) {
    const Pose2D in_submap = submap.pose.inverse() * nodes_[n].pose;
    submap.grid->insert(placed(in_submap, nodes_[n].points), in_submap.translation(),
                        placed(in_submap, nodes_[n].markings));
  }
  if (submap.finished) finishSubmap(index);
  // The insertion constraints say where the submap's content was inserted: that is now the optimised arrangement.
  // Left at the first guess they would pull the next optimisation back to it (and hold the odometry scale there).
  for (auto& c : constraints_) {
    if (c.kind == Constraint::Kind::kIntraSubmap && c.from == index) {
      c.relative = submap.pose.inverse() * nodes_[c.to].pose;
    }
  }
}

OccupancyMap GraphSlam::buildMap() const {
  std::lock_guard<std::mutex> lock(mutex_);
  OccupancyMap map;
  map.resolution = options_.resolution;
  if (submaps_.empty()) return map;
  double min_x = std::numeric_limits<double>::max(), min_y = min_x;
  double max_x = std::numeric_limits<double>::lowest(), max_y = max_x;
  // Occupied cells of every submap, in the map frame.
  std::vector<Eigen::Vector2d> occupied;
  for (const auto& submap : submaps_) {
    const std::vector<Eigen::Vector2d> active_cells =
        submap.finished ? std::vector<Eigen::Vector2d>() : occupiedCells(*submap.grid, options_.map_min_hits);
    for (const auto& cell : submap.finished ? submap.occupied_cells : active_cells) {
      const Eigen::Vector2d p = submap.pose * cell;
      occupied.push_back(p);
      min_x = std::min(min_x, p.x());
      min_y = std::min(min_y, p.y());
      max_x = std::max(max_x, p.x());
      max_y = std::max(max_y, p.y());
    }
  }
  if (occupied.empty()) return map;
  const double margin = 0.5;
  const double res = map.resolution;
  map.origin_x = std::floor((min_x - margin) / res) * res;
  map.origin_y = std::floor((min_y - margin) / res) * res;
  map.width = static_cast<int>(std::ceil((max_x + margin - map.origin_x) / res));
  map.height = static_cast<int>(std::ceil((max_y + margin - map.origin_y) / res));
  map.data.assign(static_cast<size_t>(map.width) * map.height, -1);
  for (const auto& p : occupied) {
    const int ix = static_cast<int>(std::floor((p.x() - map.origin_x) / res));
    const int iy = static_cast<int>(std::floor((p.y() - map.origin_y) / res));
    if (ix >= 0 && iy >= 0 && ix < map.width && iy < map.height)
      map.data[static_cast<size_t>(iy) * map.width + ix] = 100;
  }
  return map;
}

unsigned GraphSlam::mapVersion() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return map_version_;
}

SlamStats GraphSlam::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  SlamStats stats;
  stats.num_nodes = static_cast<int>(nodes_.size());
  stats.num_submaps = static_cast<int>(submaps_.size());
  stats.num_active_submaps = static_cast<int>(active_submaps_.size());
  stats.num_constraints = static_cast<int>(constraints_.size());
  stats.num_loop_closures = num_loop_closures_;
  stats.num_optimizations = num_optimizations_;
  stats.last_optimization_ms = last_optimization_ms_;
  for (const auto& s : submaps_) stats.grid_memory_bytes += s.grid->memoryBytes();
  for (const auto& n : nodes_)
    stats.grid_memory_bytes += (n.points.capacity() + n.markings.capacity()) * sizeof(Eigen::Vector2f);
  stats.mode = mode_;
  return stats;
}

std::vector<Pose2D> GraphSlam::nodePoses() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Pose2D> poses;
  for (const auto& n : nodes_) poses.push_back(n.pose);
  return poses;
}

std::vector<Pose2D> GraphSlam::submapPoses() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Pose2D> poses;
  for (const auto& s : submaps_) poses.push_back(s.pose);
  return poses;
}

}  // namespace carolo_slam
