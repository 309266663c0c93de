// GraphSlam on the synthetic circuit with drifting odometry: loop closure against truth, bounded cost over
// many laps, the map against the markings, poor input, and localisation on a saved map.

#include "carolo_slam/graph_slam.h"
#include "synthetic_circuit.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

namespace carolo_slam {
namespace {

using test::DriftingOdometry;
using test::SyntheticCircuit;

constexpr double kStep = 0.1;  // m between scans (1 m/s at 10 Hz)

struct Drive {
  SyntheticCircuit circuit;
  DriftingOdometry odometry{1.02, 0.01};  // 2 % scale error, 0.01 rad/m heading drift
  std::mt19937 rng{7};
  double s = 0.0;
  double time = 0.0;
  Pose2D last_truth, last_odom;
  ScanResult last_result;
  bool by_kind = false;  // hand the markings to SLAM as markings (else everything is an obstacle)

  ScanResult step(GraphSlam* slam) {
    last_truth = circuit.robotPose(s);
    last_odom = odometry.update(last_truth);
    if (by_kind) {
      std::vector<Eigen::Vector2d> boxes, markings;
      circuit.scanByKind(last_truth, &rng, &boxes, &markings);
      last_result = slam->addScan(time, last_odom, boxes, markings);
    } else {
      last_result = slam->addScan(time, last_odom, circuit.scan(last_truth, &rng));
    }
    // The node runs this in a background thread; here it runs in line, deterministically.
    if (slam->optimizationPending()) slam->runOptimization();
    s += kStep;
    time += 0.1;
    return last_result;
  }
  /** The pose SLAM reports now (map_to_odom * odom, after any optimisation of this step). */
  Pose2D estimate(const GraphSlam& slam) const { return slam.mapToOdom() * last_odom; }
  int scansPerLap() const { return static_cast<int>(std::round(circuit.lapLength() / kStep)); }
};

TEST(GraphSlam, LoopClosureBringsTheDriftDown) {
  GraphSlam slam{SlamOptions()};
  Drive drive;
  int loop_closures = 0;
  double worst_lap3 = 0.0;
  const int laps = 3;
  for (int i = 0; i < laps * drive.scansPerLap(); ++i) {
    loop_closures += drive.step(&slam).loop_closed;
    if (i >= 2 * drive.scansPerLap()) {
      worst_lap3 = std::max(worst_lap3, translationDistance(drive.estimate(slam), drive.last_truth));
    }
  }
  const double odom_error = translationDistance(drive.last_odom, drive.last_truth);
  const double slam_error = translationDistance(drive.estimate(slam), drive.last_truth);
  const double slam_angle_error = angleDistance(drive.estimate(slam), drive.last_truth);
  std::printf(
      "[ figures  ] after %d laps: odometry error %.3f m, SLAM error %.3f m / %.4f rad, worst in lap 3 %.3f m, "
      "%d loop closures\n",
      laps, odom_error, slam_error, slam_angle_error, worst_lap3, loop_closures);
  EXPECT_GT(odom_error, 1.0);  // the drift is real
  EXPECT_GE(loop_closures, 1);
  EXPECT_LT(slam_error, 0.05);
  EXPECT_LT(slam_angle_error, 0.02);
  EXPECT_LT(worst_lap3, 0.1);
  EXPECT_EQ(slam.stats().mode, SlamMode::kLocalization);
}

// A circle of nodes whose odometry reports 3 % less than the truth; a fixed submap at the origin with a few nodes
// located in it (as scan matches would): the optimiser must recover the scale and the trajectory.
TEST(PoseGraph, EstimatesTheOdometryScale) {
  constexpr double kTrueScale = 1.03;
  constexpr int kNodes = 60;
  const auto truth = [](int i) {
    const double phi = 2.0 * M_PI * i / kNodes;
    return Pose2D(3.0 * std::cos(phi), 3.0 * std::sin(phi), normalizeAngle(phi + M_PI / 2));
  };
  PoseGraphProblem problem;
  problem.submap_poses = {Pose2D()};
  Pose2D integrated = truth(0);
  for (int i = 0; i < kNodes; ++i) {
    if (i > 0) {
      Pose2D delta = truth(i - 1).inverse() * truth(i);
      delta.x /= kTrueScale;
      delta.y /= kTrueScale;
      integrated = integrated * delta;
      Constraint odometry;
      odometry.kind = Constraint::Kind::kOdometry;
      odometry.from = i - 1;
      odometry.to = i;
      odometry.relative = delta;
      odometry.translation_weight = odometry.rotation_weight = 300.0;
      problem.constraints.push_back(odometry);
    }
    problem.node_poses.push_back(integrated);
    if (i % 10 == 0) {
      Constraint located;
      located.kind = Constraint::Kind::kIntraSubmap;
      located.to = i;
      located.relative = truth(i);
      located.translation_weight = located.rotation_weight = 10.0;
      problem.constraints.push_back(located);
    }
  }
  PoseGraphProblem held = problem;
  PoseGraphOptions options;
  optimizePoseGraph(options, &held);
  EXPECT_DOUBLE_EQ(held.odometry_scale, 1.0);
  options.estimate_odometry_scale = true;
  options.max_num_iterations = 100;
  const OptimizationSummary summary = optimizePoseGraph(options, &problem);
  EXPECT_NEAR(summary.odometry_scale, kTrueScale, 2e-3);
  double worst = 0.0, worst_held = 0.0;
  for (int i = 0; i < kNodes; ++i) {
    worst = std::max(worst, translationDistance(problem.node_poses[i], truth(i)));
    worst_held = std::max(worst_held, translationDistance(held.node_poses[i], truth(i)));
  }
  std::printf("[ figures  ] odometry scale %.4f (true %.2f): worst node %.4f m, %.4f m with the scale held\n",
              summary.odometry_scale, kTrueScale, worst, worst_held);
  EXPECT_LT(worst, 0.01);
  EXPECT_GT(worst_held, 3.0 * worst);
}

// The odometry reports 2 % too much; the lidar-like boxes and posts of the circuit, matched metres back, calibrate it.
TEST(GraphSlam, CalibratesTheOdometryScale) {
  SlamOptions options;
  options.ceres_scan_matcher.translation_weight = 200.0;
  options.ceres_scan_matcher.rotation_weight = 100.0;
  options.finished_submap_matches = 2;
  options.finished_submap_min_overlap = 0.2;
  options.finished_submap_min_gap = 10;
  options.finished_submap_markings = false;
  options.finished_submap_min_degeneracy = 0.2;
  options.scale_calibration_gain = 0.1;
  options.optimize_every_n_nodes = 10;
  options.intra_submap_translation_weight = 1.0;
  options.intra_submap_rotation_weight = 3.0;
  options.odometry_translation_weight = 300.0;
  options.odometry_rotation_weight = 300.0;
  Drive drive;
  drive.odometry = DriftingOdometry{1.02, 0.0};
  drive.by_kind = true;
  GraphSlam slam(options);
  Drive uncalibrated_drive;
  uncalibrated_drive.odometry = DriftingOdometry{1.02, 0.0};
  uncalibrated_drive.by_kind = true;
  options.scale_calibration_gain = 0.0;
  GraphSlam uncalibrated(options);
  double squared = 0.0, uncalibrated_squared = 0.0;
  const int scans = 2 * drive.scansPerLap();
  for (int i = 0; i < scans; ++i) {
    drive.step(&slam);
    uncalibrated_drive.step(&uncalibrated);
    if (i >= drive.scansPerLap()) {
      squared += std::pow(translationDistance(drive.last_result.pose, drive.last_truth), 2);
      uncalibrated_squared +=
          std::pow(translationDistance(uncalibrated_drive.last_result.pose, uncalibrated_drive.last_truth), 2);
    }
  }
  const double rms = std::sqrt(squared / drive.scansPerLap());
  const double uncalibrated_rms = std::sqrt(uncalibrated_squared / drive.scansPerLap());
  std::printf("[ figures  ] odometry scale %.4f (true %.4f); lap 2 error %.3f m rms, %.3f m uncalibrated\n",
              slam.odometryScale(), 1.0 / 1.02, rms, uncalibrated_rms);
  EXPECT_NEAR(slam.odometryScale(), 1.0 / 1.02, 0.004);
  EXPECT_DOUBLE_EQ(uncalibrated.odometryScale(), 1.0);
  EXPECT_LT(rms, uncalibrated_rms);
}

TEST(GraphSlam, CostStaysBoundedOverManyLaps) {
  GraphSlam slam{SlamOptions()};
  Drive drive;
  const int laps = 8;
  SlamStats after_lap2;
  std::vector<double> lap_ms(laps, 0.0);
  double worst_late_error = 0.0;
  for (int lap = 0; lap < laps; ++lap) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < drive.scansPerLap(); ++i) {
      drive.step(&slam);
      if (lap >= 2)
        worst_late_error = std::max(worst_late_error, translationDistance(drive.estimate(slam), drive.last_truth));
    }
    lap_ms[lap] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
                  drive.scansPerLap();
    if (lap == 1) after_lap2 = slam.stats();
  }
  const SlamStats end = slam.stats();
  std::printf(
      "[ figures  ] after lap 2: %d nodes, %d submaps, %d constraints, %.1f MB; after lap %d: %d, %d, %d, %.1f MB\n",
      after_lap2.num_nodes, after_lap2.num_submaps, after_lap2.num_constraints, after_lap2.grid_memory_bytes / 1e6,
      laps, end.num_nodes, end.num_submaps, end.num_constraints, end.grid_memory_bytes / 1e6);
  std::printf("[ figures  ] ms per scan by lap:");
  for (double ms : lap_ms) std::printf(" %.2f", ms);
  std::printf("; worst error in laps 3-%d: %.3f m\n", laps, worst_late_error);
  EXPECT_EQ(end.num_nodes, after_lap2.num_nodes);
  EXPECT_EQ(end.num_submaps, after_lap2.num_submaps);
  EXPECT_EQ(end.num_constraints, after_lap2.num_constraints);
  EXPECT_EQ(end.grid_memory_bytes, after_lap2.grid_memory_bytes);
  EXPECT_LT(worst_late_error, 0.1);
}

TEST(GraphSlam, MapCellsLieOnTheMarkings) {
  GraphSlam slam{SlamOptions()};
  Drive drive;
  for (int i = 0; i < 3 * drive.scansPerLap(); ++i) drive.step(&slam);
  const OccupancyMap map = slam.buildMap();
  ASSERT_GT(map.width, 0);
  double sum2 = 0.0;
  int occupied = 0, far = 0;
  for (int iy = 0; iy < map.height; ++iy) {
    for (int ix = 0; ix < map.width; ++ix) {
      if (map.data[static_cast<size_t>(iy) * map.width + ix] != 100) continue;
      const Eigen::Vector2d center(map.origin_x + (ix + 0.5) * map.resolution,
                                   map.origin_y + (iy + 0.5) * map.resolution);
      const double d = drive.circuit.distanceToStructure(center);
      sum2 += d * d;
      far += d > 0.05;
      ++occupied;
    }
  }
  const double rms = std::sqrt(sum2 / occupied);
  std::printf("[ figures  ] map: %d occupied cells, rms distance to the markings %.4f m, %.2f %% farther than 5 cm\n",
              occupied, rms, 100.0 * far / occupied);
  EXPECT_GT(occupied, 1000);
  // A cell centre is up to 1.8 cm from a point inside it and the points have 1 cm noise (about 1.5 cm rms
  // together); the rest is what one loop closure leaves of the first lap's drift, the same few centimetres
  // as the localisation error in lap 3 (measured 3.4-4.2 cm rms, 14-26 % of the cells beyond 5 cm).
  EXPECT_LT(rms, 0.05);
  EXPECT_LT(far, occupied * 35 / 100);
}

TEST(GraphSlam, PoorInputKeepsTheOdometryPrior) {
  GraphSlam slam{SlamOptions()};
  Drive drive;
  for (int i = 0; i < 40; ++i) drive.step(&slam);
  // Too few points: the prior, no jump, reported.
  const Pose2D odom = drive.odometry.update(drive.circuit.robotPose(drive.s));
  const Pose2D prior = slam.mapToOdom() * odom;
  const ScanResult few = slam.addScan(drive.time, odom, {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(1.0, 0.1)});
  EXPECT_FALSE(few.matched);
  EXPECT_NE(few.quality, "good");
  EXPECT_NEAR(translationDistance(few.pose, prior), 0.0, 1e-9);
  // Points that match nothing (a scan from elsewhere): the prior again.
  std::vector<Eigen::Vector2d> junk;
  for (int i = 0; i < 200; ++i) junk.emplace_back(0.5 + 0.01 * i, 3.0 + 0.3 * std::sin(0.2 * i));
  const ScanResult poor = slam.addScan(drive.time + 0.1, odom, junk);
  EXPECT_FALSE(poor.matched);
  EXPECT_NEAR(translationDistance(poor.pose, prior), 0.0, 1e-9);
  EXPECT_GT(poor.covariance(0, 0), few.covariance(0, 0) - 1e-12);
  // No points at all: no crash, the prior.
  EXPECT_FALSE(slam.addScan(drive.time + 0.2, odom, {}).matched);
}

TEST(GraphSlam, ResetOdometryCarriesOn) {
  GraphSlam slam{SlamOptions()};
  Drive drive;
  for (int i = 0; i < 60; ++i) drive.step(&slam);
  const int nodes = slam.stats().num_nodes;
  slam.resetOdometry();
  for (int i = 0; i < 20; ++i) drive.step(&slam);
  EXPECT_GT(slam.stats().num_nodes, nodes);
  EXPECT_LT(translationDistance(drive.estimate(slam), drive.last_truth), 0.1);
}

TEST(GraphSlam, LocalizesOnASavedMap) {
  OccupancyMap map;
  {
    GraphSlam mapping{SlamOptions()};
    Drive drive;
    for (int i = 0; i < 2 * drive.scansPerLap(); ++i) drive.step(&mapping);
    map = mapping.buildMap();
  }
  GraphSlam slam{SlamOptions()};
  ASSERT_TRUE(slam.loadMap(map));
  Drive drive;
  drive.s = 3.0;  // start somewhere else than the mapping run, with a wrong initial guess
  const Pose2D truth = drive.circuit.robotPose(drive.s);
  slam.setInitialPose(Pose2D(truth.x + 0.3, truth.y - 0.2, truth.theta + 0.1));
  double worst = 0.0;
  for (int i = 0; i < drive.scansPerLap(); ++i) {
    drive.step(&slam);
    if (i >= 5) worst = std::max(worst, translationDistance(drive.estimate(slam), drive.last_truth));
  }
  const SlamStats stats = slam.stats();
  std::printf("[ figures  ] localisation on a saved map: worst error %.3f m over a lap (after 5 scans)\n", worst);
  EXPECT_LT(worst, 0.12);  // the saved map carries the mapping run's few cm of distortion
  EXPECT_EQ(stats.num_nodes, 0);
  EXPECT_EQ(stats.num_submaps, 1);
}

}  // namespace
}  // namespace carolo_slam

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
