// The matchers against ground truth on the synthetic circuit: a submap built from true poses, a fresh noisy
// scan matched from a perturbed start.

#include "carolo_slam/scan_matcher.h"
#include "synthetic_circuit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace carolo_slam {
namespace {

using test::SyntheticCircuit;

// Thresholds: cells are 2.5 cm and the points have 1 cm noise; a match is good when it is well inside a
// cell (1.5 cm) and the heading error moves a point 2 m ahead by less than that (0.0075 rad).
constexpr double kMaxTranslationError = 0.015;
constexpr double kMaxRotationError = 0.0075;

SubmapGrid buildGrid(const SyntheticCircuit& circuit, double s_from, double s_to, std::mt19937* rng) {
  SubmapGrid grid(0.025, 0.04);
  for (double s = s_from; s <= s_to; s += 0.1) {
    const Pose2D pose = circuit.robotPose(s);
    std::vector<Eigen::Vector2d> world;
    for (const auto& p : circuit.scan(pose, rng)) world.push_back(pose * p);
    grid.insert(world, pose.translation());
  }
  grid.buildCoarse(4);
  return grid;
}

// A straight road along x in [x_from, x_to), a point every 2 cm: solid lines at y = -0.2 and 0.6 and, if
// dashed, a centre line at y = 0.2 dashed 0.2 m on, 0.2 m off from x_from.
std::vector<Eigen::Vector2d> straightRoad(double x_from, double x_to, bool dashed) {
  std::vector<Eigen::Vector2d> points;
  for (double x = x_from; x < x_to; x += 0.02) {
    points.emplace_back(x, -0.2);
    points.emplace_back(x, 0.6);
    if (dashed && std::fmod(x - x_from, 0.4) < 0.2) points.emplace_back(x, 0.2);
  }
  return points;
}

// The worst translation and rotation error of a test's matches against ground truth.
struct WorstError {
  double translation = 0.0, rotation = 0.0;

  void add(const Pose2D& pose, const Pose2D& truth) {
    translation = std::max(translation, translationDistance(pose, truth));
    rotation = std::max(rotation, angleDistance(pose, truth));
  }
  // Prints the figures (which matcher, from which start offsets) and checks them against the thresholds.
  void expectGood(const char* matcher, const char* offsets) const {
    std::printf("[ figures  ] %s worst error from %s offsets: %.4f m, %.5f rad\n", matcher, offsets, translation,
                rotation);
    EXPECT_LT(translation, kMaxTranslationError);
    EXPECT_LT(rotation, kMaxRotationError);
  }
};

TEST(CeresScanMatcher, RecoversKnownOffsetsInACurve) {
  SyntheticCircuit circuit;
  std::mt19937 rng(1);
  // s = 7.5 .. 10.5: the end of the first straight and the first half circle.
  const SubmapGrid grid = buildGrid(circuit, 6.5, 11.5, &rng);
  CeresMatcherOptions options;
  options.translation_weight = 0.0;  // no prior: the grid alone must bring the pose back
  options.rotation_weight = 0.0;
  options.max_num_iterations = 30;
  const CeresScanMatcher matcher(options);
  WorstError worst;
  const double offsets[][3] = {{0.05, 0.0, 0.0},   {0.0, -0.05, 0.0},    {0.0, 0.0, 0.05},    {-0.04, 0.03, -0.03},
                               {0.03, 0.04, 0.04}, {-0.05, -0.02, 0.02}, {0.02, -0.05, -0.05}};
  for (double s : {8.0, 9.0, 10.0}) {
    const Pose2D truth = circuit.robotPose(s);
    const auto scan = voxelFilter(circuit.scan(truth, &rng), 0.05, 400);
    for (const auto& o : offsets) {
      const Pose2D start(truth.x + o[0], truth.y + o[1], truth.theta + o[2]);
      const MatchResult result = matcher.match(grid.likelihood(), scan, start, start);
      worst.add(result.pose, truth);
      EXPECT_GT(result.score, 0.6);
    }
  }
  worst.expectGood("Ceres matcher", "5 cm / 0.05 rad");
}

TEST(CeresScanMatcher, PriorHoldsTheUnobservableDirection) {
  // Solid lines only along a straight: nothing fixes the position along the road but the prior.
  SubmapGrid grid(0.025, 0.04);
  grid.insert(straightRoad(-1.0, 6.0, false), Eigen::Vector2d::Zero());
  const std::vector<Eigen::Vector2d> scan = straightRoad(0.3, 2.0, false);
  const CeresScanMatcher matcher{CeresMatcherOptions()};
  const Pose2D prior(1.0, 0.03, 0.0);
  const MatchResult result = matcher.match(grid.likelihood(), scan, prior, prior);
  EXPECT_NEAR(result.pose.x, 1.0, 0.01);  // along the road: the prior
  EXPECT_NEAR(result.pose.y, 0.0, 0.02);  // across: the lines pull most of the 3 cm back
  EXPECT_LT(result.degeneracy, 0.05);     // and the matcher says so
}

TEST(CorrelativeScanMatcher, FindsLargeOffsetsAndRefines) {
  SyntheticCircuit circuit;
  std::mt19937 rng(2);
  const SubmapGrid grid = buildGrid(circuit, 6.5, 11.5, &rng);
  const CorrelativeScanMatcher search{CorrelativeMatcherOptions()};
  CeresMatcherOptions refine_options;
  refine_options.translation_weight = refine_options.rotation_weight = 0.0;
  const CeresScanMatcher refine(refine_options);
  WorstError worst;
  for (double s : {8.0, 9.5}) {
    const Pose2D truth = circuit.robotPose(s);
    const auto scan = circuit.scan(truth, &rng);
    for (const auto& o : {Pose2D(0.6, -0.4, 0.2), Pose2D(-0.5, 0.5, -0.25), Pose2D(0.3, 0.7, 0.1)}) {
      const Pose2D start(truth.x + o.x, truth.y + o.y, truth.theta + o.theta);
      const SearchResult found = search.search(grid, scan, start);
      ASSERT_TRUE(found.found) << "score " << found.score << " runner-up " << found.runner_up_score;
      const MatchResult refined = refine.match(grid.likelihood(), voxelFilter(scan, 0.05, 400), found.pose, found.pose);
      worst.add(refined.pose, truth);
    }
  }
  worst.expectGood("correlative + Ceres", "0.7 m / 0.25 rad");
}

TEST(CorrelativeScanMatcher, RefusesAmbiguousStraight) {
  // Periodic dashes between solid lines: shifted by a dash period the scan fits as well.
  SubmapGrid grid(0.025, 0.04);
  const std::vector<Eigen::Vector2d> lines = straightRoad(-2.0, 8.0, true);
  grid.insert(lines, Eigen::Vector2d::Zero());
  grid.buildCoarse(4);
  std::vector<Eigen::Vector2d> scan;
  for (const auto& p : lines) {
    if (p.x() > 2.3 && p.x() < 4.0) scan.emplace_back(p.x() - 2.0, p.y());
  }
  const SearchResult found =
      CorrelativeScanMatcher(CorrelativeMatcherOptions()).search(grid, scan, Pose2D(2.1, 0.0, 0.0));
  EXPECT_TRUE(found.ambiguous);
  EXPECT_FALSE(found.found);
}

TEST(SubmapGrid, MarkingsHaveTheirOwnObservedArea) {
  // A wall 4 m ahead (lidar) and a marking line seen up to 2 m: beyond 2 m the line is unknown, not absent.
  SubmapGrid grid(0.025, 0.03);
  std::vector<Eigen::Vector2d> wall, line;
  for (double y = -1.0; y <= 1.0; y += 0.02) wall.emplace_back(4.0, y);
  for (double x = 0.3; x <= 2.0; x += 0.02) line.emplace_back(x, 0.5);
  grid.insert(wall, Eigen::Vector2d::Zero(), line);
  EXPECT_TRUE(grid.observed(Eigen::Vector2d(3.0, 0.5)));          // the lidar saw up to the wall
  EXPECT_FALSE(grid.markingObserved(Eigen::Vector2d(3.0, 0.5)));  // the camera did not
  EXPECT_TRUE(grid.markingObserved(Eigen::Vector2d(1.5, 0.5)));
  EXPECT_FALSE(grid.observed(Eigen::Vector2d(4.5, 0.0)));  // behind the wall
  // Both kinds are hits in the map.
  const int ix = static_cast<int>(std::lround((1.5 - grid.cellCenter(0, 0).x()) / 0.025));
  const int iy = static_cast<int>(std::lround((0.5 - grid.cellCenter(0, 0).y()) / 0.025));
  EXPECT_GT(grid.hits(ix, iy), 0);
}

TEST(VoxelFilter, KeepsOnePointPerVoxelAndCapsTheCount) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 1000; ++i) points.emplace_back(0.001 * i, 0.0);  // 1 m of dense points
  EXPECT_EQ(voxelFilter(points, 0.1, 0).size(), 10u);
  EXPECT_EQ(voxelFilter(points, 0.01, 50).size(), 50u);
}

}  // namespace
}  // namespace carolo_slam

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
