#ifndef CAROLO_SLAM_GRAPH_SLAM_H_
#define CAROLO_SLAM_GRAPH_SLAM_H_

#include "carolo_slam/map_io.h"
#include "carolo_slam/pose2d.h"
#include "carolo_slam/pose_graph.h"
#include "carolo_slam/scan_matcher.h"
#include "carolo_slam/submap_grid.h"

#include <Eigen/Core>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace carolo_slam {

struct SlamOptions {
  // submaps
  double resolution = 0.025;       // m per cell; road markings are 2-5 cm wide
  double likelihood_sigma = 0.03;  // m, width of the likelihood field around each hit (the matcher's basin)
  int num_range_data = 60;         // nodes inserted per submap; two submaps are active, overlapping by half
  // range data
  double min_range = 0.05;          // m, points closer to the robot are dropped
  double max_range = 5.0;           // m, points farther are dropped
  double voxel_filter_size = 0.05;  // m, matching uses one point per voxel
  int max_matching_points = 400;    // and at most this many
  int min_matching_points = 20;     // fewer: the scan is not matched (the odometry prior is kept)
  double observed_margin = 0.01;    // m, tracking uses points this far inside the observed area (about the noise)
  // motion filter: a scan becomes a graph node when the robot moved this much since the last node
  double motion_filter_max_distance = 0.1;  // m
  double motion_filter_max_angle = 0.1;     // rad
  double motion_filter_max_time = 5.0;      // s
  // tracking
  CeresMatcherOptions ceres_scan_matcher;
  // The prior of the matches whose start is not the odometry (refining a correlative search, the matches against
  // finished submaps): loosely held, so that the grid decides.
  double loose_translation_weight = 0.2;  // 1/m
  double loose_rotation_weight = 0.1;     // 1/rad
  double min_match_score = 0.35;          // a match scoring less keeps the odometry prior
  double max_correction_distance = 0.3;   // m, a match moving the prior farther is refused
  double max_correction_angle = 0.25;     // rad
  int relocalize_after_poor_scans = 10;   // in localisation: a correlative search after this many poor scans
  // loop closure (constraint builder)
  CorrelativeMatcherOptions constraint_builder;
  double loop_closure_max_distance = 1.5;  // m, finished submaps with a node this close are searched
  double loop_closure_max_angle = 0.8;     // rad, and heading this close
  int loop_closure_node_stride = 3;        // search every n-th node while mapping
  int max_loop_candidates = 2;             // submaps searched per node
  int max_loop_constraints_per_submap = 8;
  double loop_closure_min_overlap = 0.8;  // fraction of the scan inside the submap's observed area at the estimate
  // localisation within existing submaps: a pose is covered when a finished submap has a node this close
  double coverage_radius = 0.6;                // m
  double coverage_max_angle = 0.8;             // rad
  int covered_nodes_before_localization = 60;  // covered nodes without a loop closure that still switch
  // pose graph weights (1 / standard deviation, in 1/m and 1/rad)
  double intra_submap_translation_weight = 30.0;
  double intra_submap_rotation_weight = 100.0;
  double odometry_translation_weight = 100.0;
  double odometry_rotation_weight = 200.0;
  double loop_closure_translation_weight = 30.0;
  double loop_closure_rotation_weight = 50.0;
  int optimize_every_n_nodes = 60;
  PoseGraphOptions optimization;
  // After an optimisation, a submap whose nodes moved in it by more than this is rebuilt from its nodes' scans at
  // their optimised poses (so the map and the next matches follow the optimised trajectory, not the first guess).
  double submap_rebuild_tolerance = 0.002;  // m, and rad
  // Each new node is also matched (loosely held) against the newest finished submaps of its own lap: metres of
  // travel apart instead of one node step, these constraints observe the odometry's scale.
  int finished_submap_matches = 0;              // submaps per node (0: none)
  double finished_submap_min_overlap = 0.5;     // fraction of the scan in the submap's observed area
  int finished_submap_min_points = 20;          // and at least this many points there
  bool finished_submap_markings = true;         // false: only the obstacles (lidar) are matched there
  int finished_submap_min_gap = 15;             // nodes between the submap's last node and this one (the lever arm)
  double finished_submap_min_degeneracy = 0.0;  // a match held along one direction only is not used
  // Odometry scale calibration from those matches: a match lying `along` metres ahead of the prediction, at a lever of
  // `lever` metres of travel from the submap's nodes, multiplies the scale by 1 + gain * along / lever.
  double scale_calibration_gain = 0.0;             // 0: the scale stays 1
  double scale_calibration_min_lever = 1.0;        // m
  double scale_calibration_max_innovation = 0.02;  // along / lever is capped to this
  // map
  int map_min_hits = 2;  // a cell is occupied after this many hits in one submap
};

enum class SlamMode { kMapping, kLocalization };

/** What happened with one scan. */
struct ScanResult {
  Pose2D pose;                                               // robot in the map frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // x, y, theta
  bool matched = false;                                      // the pose is the match (else the odometry prior)
  double score = 0.0;                                        // tracking match score, in [0, 1]
  double degeneracy = 0.0;  // 0: the match held only along one direction (a straight), 1: well conditioned
  int num_points = 0;       // points after the range filter
  bool node_added = false;
  bool loop_closed = false;
  bool relocalized = false;
  SlamMode mode = SlamMode::kMapping;
  std::string quality;  // "good" or why the prior was kept
};

struct SlamStats {
  int num_nodes = 0;
  int num_submaps = 0;
  int num_active_submaps = 0;
  int num_constraints = 0;
  int num_loop_closures = 0;
  int num_optimizations = 0;
  double last_optimization_ms = 0.0;
  size_t grid_memory_bytes = 0;
  SlamMode mode = SlamMode::kMapping;
};

/**
 * 2D graph SLAM on combined lidar + road-marking clouds (ROS-free; thread-safe).
 *
 * Tracking: every scan is matched (CeresScanMatcher) against a submap, starting from the odometry prior
 * map_to_odom * odom_pose. Mapping: a scan that passes the motion filter becomes a node, inserted into the two
 * active submaps. Loop closure: nodes are searched (CorrelativeScanMatcher) in nearby finished submaps of
 * earlier laps; a good, unambiguous match adds a constraint and asks for an optimisation (runOptimization,
 * meant for a background thread).
 *
 * Cost on a circuit is bounded: once the robot is in a region a finished submap covers and a loop closure
 * tied it to that submap, SLAM switches to localisation: it tracks against the finished submaps and adds
 * neither nodes, submaps nor constraints. It maps again only where no submap covers the pose.
 */
class GraphSlam {
 public:
  explicit GraphSlam(const SlamOptions& options);

  /**
   * Processes one scan: odom_pose is odom -> robot at the scan's stamp; points (obstacles: the lidar) and markings
   * (road markings, see SubmapGrid::markingObserved) are in the robot frame.
   */
  ScanResult addScan(double stamp, const Pose2D& odom_pose, const std::vector<Eigen::Vector2d>& points,
                     const std::vector<Eigen::Vector2d>& markings = {});

  /** map -> odom, the correction to publish. */
  Pose2D mapToOdom() const;

  /** The odometry's scale factor as the last optimisation estimated it (1 until then). */
  double odometryScale() const;

  /** The odometry was reset (time jump): the next scan starts a new odometry reference. */
  void resetOdometry();

  /** Sets the robot's map pose at the next scan and relocalises around it (a correlative search). */
  void setInitialPose(const Pose2D& map_pose);

  /** Localisation only on a saved map: the map becomes one fixed submap. Returns false on an empty map. */
  bool loadMap(const OccupancyMap& map);

  bool optimizationPending() const;
  /** Optimises a snapshot of the graph (the solve runs without the lock) and applies the result. */
  OptimizationSummary runOptimization();

  /** The occupancy map of all submaps (occupied 100, unknown -1). */
  OccupancyMap buildMap() const;
  /** Increases whenever the map changes. */
  unsigned mapVersion() const;

  SlamStats stats() const;
  std::vector<Pose2D> nodePoses() const;
  std::vector<Pose2D> submapPoses() const;

 private:
  struct Node {
    Pose2D pose;  // map frame
    Pose2D odom;
    double stamp = 0.0;
    std::vector<int> submaps;
    // robot frame, range-filtered: the submaps are rebuilt from them
    std::vector<Eigen::Vector2f> points;
    std::vector<Eigen::Vector2f> markings;
    double path = 0.0;  // m travelled since the first node (scaled odometry)
  };
  // A scan's points for matching, by kind (each kind is tested against its own observed area).
  struct MatchingPoints {
    std::vector<Eigen::Vector2d> obstacles;
    std::vector<Eigen::Vector2d> markings;
  };
  MatchingPoints matchingPoints(const std::vector<Eigen::Vector2d>& obstacles,
                                const std::vector<Eigen::Vector2d>& markings) const;
  // The points that fall where the submap has looked, pushed outwards by margin first.
  static std::vector<Eigen::Vector2d> knownAreaPoints(const SubmapGrid& grid, const Pose2D& in_submap,
                                                      const MatchingPoints& points, double margin);
  struct Submap {
    Pose2D pose;  // map frame
    std::unique_ptr<SubmapGrid> grid;
    int num_inserted = 0;
    bool finished = false;
    std::vector<int> nodes;
    int num_loop_constraints = 0;
    std::vector<Eigen::Vector2d> occupied_cells;  // submap frame; filled when finished (the map is built from it)
  };
  static std::vector<Eigen::Vector2d> occupiedCells(const SubmapGrid& grid, int min_hits);

  std::vector<Eigen::Vector2d> rangeFilter(const std::vector<Eigen::Vector2d>& points) const;
  int createSubmap(const Pose2D& pose);
  void finishSubmap(int index);
  // Appends a constraint of `kind` with that kind's weights from the options.
  void addConstraint(Constraint::Kind kind, int from, int to, const Pose2D& relative);
  int addNode(double stamp, const Pose2D& pose, const Pose2D& odom, const std::vector<Eigen::Vector2d>& points,
              const std::vector<Eigen::Vector2d>& markings);
  void matchRecentFinishedSubmaps(int node, const MatchingPoints& matching_points);
  bool searchLoopClosures(int node, const std::vector<Eigen::Vector2d>& points, int* closed_submap,
                          Pose2D* closed_pose);
  int nearestCoveringNode(const Pose2D& pose, double radius, bool old_only, int current_node) const;
  int trackingSubmapFor(const Pose2D& pose) const;
  void switchToLocalization(int tracked_submap);
  bool relocalize(int submap, const std::vector<Eigen::Vector2d>& points, const Pose2D& around, Pose2D* pose);
  void setMapToOdom(const Pose2D& map_to_odom);
  Pose2D predictPose(const Pose2D& odom_pose) const;
  // Re-inserts the nodes of every submap they moved in by more than submap_rebuild_tolerance.
  void rebuildMovedSubmaps(const std::vector<Pose2D>& submaps_before, const std::vector<Pose2D>& nodes_before);
  void rebuildSubmap(int index);

  SlamOptions options_;
  CeresScanMatcher tracking_matcher_;
  CeresScanMatcher refinement_matcher_;
  CorrelativeScanMatcher correlative_matcher_;

  mutable std::mutex mutex_;  // the graph, the submaps, the frontend state
  std::vector<Node> nodes_;
  std::vector<Submap> submaps_;
  std::vector<Constraint> constraints_;
  std::vector<int> active_submaps_;  // oldest first (the one matched against)
  SlamMode mode_ = SlamMode::kMapping;
  bool localization_only_ = false;
  int reference_submap_ = -1;  // the frontend's pose is relative to this submap (corrected with it)
  int tracked_submap_ = -1;    // localisation target
  int link_submap_ = -1;       // after localisation, the first new node is tied to this submap
  int last_odometry_node_ = -1;
  // The frontend's last pose and its odometry: the next prior is this pose moved by the scaled odometry since.
  bool have_frontend_pose_ = false;
  Pose2D frontend_pose_;
  Pose2D frontend_odom_;
  double odometry_scale_ = 1.0;
  int scale_calibration_matches_ = 0;
  bool have_last_node_ = false;
  Pose2D last_node_odom_;
  double last_node_stamp_ = 0.0;
  int covered_nodes_ = 0;
  int poor_scans_ = 0;
  int nodes_since_optimization_ = 0;
  bool optimization_pending_ = false;
  bool relocalize_next_ = false;
  int relocalize_attempts_left_ = 0;
  bool have_initial_pose_ = false;
  Pose2D initial_pose_;
  Eigen::Matrix3d last_covariance_ = Eigen::Matrix3d::Identity() * 1e-4;
  int num_loop_closures_ = 0;
  int num_optimizations_ = 0;
  double last_optimization_ms_ = 0.0;
  unsigned map_version_ = 0;

  mutable std::mutex tf_mutex_;
  Pose2D map_to_odom_;
};

}  // namespace carolo_slam

#endif  // CAROLO_SLAM_GRAPH_SLAM_H_
