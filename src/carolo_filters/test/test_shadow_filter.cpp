// The shadow filter against constructed scans (analytic geometry) and a brute-force reference, on the
// robot's lidar as the robot config ROBOT_CONFIG (set by CMake) describes it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "carolo_filters/shadow_filter.h"
#include "robot_lidar.h"

using carolo_filters::ShadowFilter;
using carolo_filters::ShadowFilterParams;

namespace {
constexpr double kPi = 3.14159265358979323846;

/** The robot's lidar: what the filter sees of it. */
struct Lidar {
  int beams;
  double angle_min;  // [rad]
  double increment;  // [rad]
  double range_min;  // [m]
  double range_max;  // [m]
};

Lidar loadLidar(const std::string& file) {
  const carolo_filters::test::RobotLidar lidar = carolo_filters::test::readRobotLidar(file);
  return {lidar.samples, lidar.angle_min, lidar.increment(), lidar.range_min, lidar.range_max};
}

/** The robot's lidar, read once; a test that cannot read it fails with the message naming file and key. */
const Lidar& robotLidar() {
  static const Lidar lidar = loadLidar(ROBOT_CONFIG);
  return lidar;
}

/** Throws unless the scene's ranges nearest .. farthest lie within the lidar's range (it is made for that). */
void requireSceneInRange(double nearest, double farthest) {
  const Lidar& lidar = robotLidar();
  if (nearest >= lidar.range_min && farthest <= lidar.range_max) return;
  std::ostringstream message;
  message << "the test scene spans " << nearest << " .. " << farthest << " m, outside the lidar's range "
          << lidar.range_min << " .. " << lidar.range_max << " m in " << ROBOT_CONFIG;
  throw std::runtime_error(message.str());
}

double beamAngle(int i) {
  return robotLidar().angle_min + i * robotLidar().increment;
}

// Range along beam angle `a` to the axis-aligned box [x0, x1] x [y0, y1] (slab method), or inf.
double rayBox(double a, double x0, double x1, double y0, double y1) {
  const double dx = std::cos(a), dy = std::sin(a);
  double t_near = -std::numeric_limits<double>::infinity(), t_far = std::numeric_limits<double>::infinity();
  const double lo[2] = {x0, y0}, hi[2] = {x1, y1}, d[2] = {dx, dy};
  for (int k = 0; k < 2; ++k) {
    if (std::fabs(d[k]) < 1e-12) {
      if (0.0 < lo[k] || 0.0 > hi[k]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double t0 = lo[k] / d[k], t1 = hi[k] / d[k];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  return (t_near <= t_far && t_near > 0.0) ? t_near : std::numeric_limits<double>::infinity();
}

// Range to a wall x = wall_x (only ahead), or inf.
double rayWall(double a, double wall_x) {
  const double c = std::cos(a);
  return c > 1e-9 ? wall_x / c : std::numeric_limits<double>::infinity();
}

// laser_filters' rule written the slow, obvious way: Cartesian points, the angle at p_i between the
// outgoing ray and the vector from p_j to p_i by acos of the dot product, std::set of deletions.
// A no-return neighbour (+inf, beyond range_max) stands for a point at range_max.
std::set<int> referenceRemoved(const std::vector<float>& r, const ShadowFilterParams& p) {
  const Lidar& lidar = robotLidar();
  const int n = static_cast<int>(r.size());
  auto valid = [&](int k) { return std::isfinite(r[k]) && r[k] >= lidar.range_min && r[k] <= lidar.range_max; };
  auto partner = [&](int k) {
    return valid(k) ? static_cast<double>(r[k]) : (r[k] > lidar.range_max ? lidar.range_max : -1.0);
  };
  std::set<int> removed;
  for (int i = 0; i < n; ++i) {
    if (!valid(i)) continue;
    const double pix = r[i] * std::cos(beamAngle(i)), piy = r[i] * std::sin(beamAngle(i));
    for (int j = i - p.window; j <= i + p.window; ++j) {
      if (j == i || j < 0 || j >= n || partner(j) < 0.0) continue;
      const double rj = partner(j);
      const double pjx = rj * std::cos(beamAngle(j)), pjy = rj * std::sin(beamAngle(j));
      const double vx = pix - pjx, vy = piy - pjy;
      const double cosine = (vx * pix + vy * piy) / (std::hypot(vx, vy) * std::hypot(pix, piy));
      const double angle = std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / kPi;
      if (angle < p.min_angle || angle > p.max_angle) {
        for (int k = std::max(0, i - p.neighbors); k <= std::min(n - 1, i + p.neighbors); ++k)
          if (valid(k) && r[k] > r[i]) removed.insert(k);
        if (p.remove_shadow_start_point) removed.insert(i);
      }
    }
  }
  return removed;
}

struct BoxScene {
  std::vector<float> ranges;
  std::vector<int> box_beams;   // the beams that see the box
  std::vector<int> veil_beams;  // mixed pixels inserted beside the box
};

// A 0.4 x 0.4 m box 1.2 m ahead of the lidar in front of a wall 3.5 m ahead; beside both box
// edges `veil` beams return a range between box and wall (the mixed-pixel effect).
BoxScene boxScene(int veil) {
  const Lidar& lidar = robotLidar();
  requireSceneInRange(1.2, 3.5);
  BoxScene scene;
  scene.ranges.resize(lidar.beams);
  for (int i = 0; i < lidar.beams; ++i) {
    const double a = beamAngle(i);
    const double box = rayBox(a, 1.2, 1.6, -0.2, 0.2);
    const double wall = rayWall(a, 3.5);
    const double r = std::min(box, wall);
    scene.ranges[i] =
        static_cast<float>(std::isfinite(r) && r <= lidar.range_max ? r : std::numeric_limits<double>::infinity());
    if (std::isfinite(box)) scene.box_beams.push_back(i);
  }
  const int first = scene.box_beams.front(), last = scene.box_beams.back();
  for (int k = 1; k <= veil; ++k) {
    const double mix = static_cast<double>(k) / (veil + 1);
    for (int edge : {first - k, last + k}) {
      const int neighbour_on_box = edge < first ? first : last;
      scene.ranges[edge] = static_cast<float>(scene.ranges[neighbour_on_box] +
                                              mix * (scene.ranges[edge] - scene.ranges[neighbour_on_box]));
      scene.veil_beams.push_back(edge);
    }
  }
  return scene;
}
}  // namespace

TEST(ShadowFilter, RemovesTheVeilAndKeepsTheBoxOutline) {
  const Lidar& lidar = robotLidar();
  for (int veil = 1; veil <= 3; ++veil) {
    BoxScene scene = boxScene(veil);
    ASSERT_GT(scene.box_beams.size(), 10u);
    std::vector<float> ranges = scene.ranges;
    ShadowFilter filter{ShadowFilterParams{}};
    filter.apply(ranges, lidar.increment, lidar.range_min, lidar.range_max);
    for (int i : scene.veil_beams)
      EXPECT_TRUE(std::isnan(ranges[i])) << "veil beam " << i << " kept (veil " << veil << ")";
    for (int i : scene.box_beams)
      EXPECT_FLOAT_EQ(ranges[i], scene.ranges[i]) << "box beam " << i << " removed (veil " << veil << ")";
    // Only points behind the box edges may go: every removed beam is farther than the box and within
    // `neighbors` beams of a shadow start, which is a veil beam or the wall beam next to the veil.
    const int first = scene.box_beams.front(), last = scene.box_beams.back();
    for (int i = 0; i < lidar.beams; ++i) {
      if (!std::isnan(ranges[i])) continue;
      const int reach = 20 + veil + 1;
      EXPECT_TRUE((i >= first - reach && i < first) || (i > last && i <= last + reach)) << i;
      EXPECT_GT(scene.ranges[i], 1.2f);
    }
  }
}

TEST(ShadowFilter, LeavesAScanWithoutDepthEdgesAlone) {
  const Lidar& lidar = robotLidar();
  requireSceneInRange(2.0, 3.9);
  std::vector<float> ranges(lidar.beams);
  for (int i = 0; i < lidar.beams; ++i) ranges[i] = static_cast<float>(std::min(rayWall(beamAngle(i), 2.0), 3.9));
  // The wall seen head-on and out to 60 deg: the line between neighbours is far from the beam.
  std::vector<float> in = ranges;
  ShadowFilter filter{ShadowFilterParams{}};
  filter.apply(ranges, lidar.increment, lidar.range_min, lidar.range_max);
  for (int i = 0; i < lidar.beams; ++i) {
    const double incidence = std::fabs(beamAngle(i)) * 180.0 / kPi;
    if (incidence < 60.0) EXPECT_FLOAT_EQ(ranges[i], in[i]) << i;
  }
}

TEST(ShadowFilter, RemovesAGrazingWallAsLaserFiltersDoes) {
  const Lidar& lidar = robotLidar();
  // A wall seen at more than 80 deg incidence looks like a veil: the rule removes its far part,
  // exactly as the reference does. This documents the limit of the method.
  std::vector<float> ranges(lidar.beams, std::numeric_limits<float>::infinity());
  for (int i = 0; i < lidar.beams; ++i) {
    const double r = rayWall(beamAngle(i), 0.5);
    if (r <= lidar.range_max) ranges[i] = static_cast<float>(r);
  }
  const std::set<int> expected = referenceRemoved(ranges, ShadowFilterParams{});
  ShadowFilter filter{ShadowFilterParams{}};
  filter.apply(ranges, lidar.increment, lidar.range_min, lidar.range_max);
  EXPECT_FALSE(expected.empty());
  for (int i = 0; i < lidar.beams; ++i) EXPECT_EQ(std::isnan(ranges[i]), expected.count(i) == 1) << i;
}

TEST(ShadowFilter, MatchesTheBruteForceReferenceOnRandomScenes) {
  const Lidar& lidar = robotLidar();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    ShadowFilterParams p;
    p.window = 1 + trial % 3;
    p.neighbors = (trial * 7) % 25;
    p.remove_shadow_start_point = trial % 2 == 0;
    p.min_angle = 5.0 + trial % 4 * 5.0;
    p.max_angle = 175.0 - trial % 4 * 5.0;
    // Piecewise scenes: segments at random depths with noise, veils, NaN and inf gaps.
    std::vector<float> ranges(lidar.beams);
    double depth = 1.0;
    for (int i = 0; i < lidar.beams; ++i) {
      if (uniform(rng) < 0.03) depth = 0.2 + 3.7 * uniform(rng);
      const double u = uniform(rng);
      if (u < 0.01)
        ranges[i] = std::numeric_limits<float>::quiet_NaN();
      else if (u < 0.02)
        ranges[i] = std::numeric_limits<float>::infinity();
      else if (u < 0.03)
        ranges[i] = 0.5f * static_cast<float>(depth + 0.2 + 3.7 * uniform(rng));
      else
        ranges[i] = static_cast<float>(depth + 0.01 * (uniform(rng) - 0.5));
    }
    const std::set<int> expected = referenceRemoved(ranges, p);
    ShadowFilter filter(p);
    std::vector<float> out = ranges;
    const size_t count = filter.apply(out, lidar.increment, lidar.range_min, lidar.range_max);
    ASSERT_EQ(count, expected.size()) << "trial " << trial;
    for (int i = 0; i < lidar.beams; ++i) {
      if (expected.count(i))
        ASSERT_TRUE(std::isnan(out[i])) << "trial " << trial << " beam " << i;
      else if (std::isnan(ranges[i]))
        ASSERT_TRUE(std::isnan(out[i]));
      else
        ASSERT_EQ(out[i], ranges[i]) << "trial " << trial << " beam " << i;
    }
  }
}

TEST(ShadowFilter, PassesInvalidReturnsThroughUntouched) {
  const Lidar& lidar = robotLidar();
  BoxScene scene = boxScene(2);
  std::vector<float> ranges = scene.ranges;
  // Invalid beams in the middle of the box and in the veil.
  const int in_box = scene.box_beams[scene.box_beams.size() / 2];
  ranges[in_box] = std::numeric_limits<float>::quiet_NaN();
  ranges[in_box + 1] = std::numeric_limits<float>::infinity();
  ranges[in_box + 2] = -std::numeric_limits<float>::infinity();
  ASSERT_LT(0.01, lidar.range_min) << "the test's short return must lie below range_min";
  ranges[in_box + 3] = 0.01f;  // below range_min
  ShadowFilter filter{ShadowFilterParams{}};
  filter.apply(ranges, lidar.increment, lidar.range_min, lidar.range_max);
  EXPECT_TRUE(std::isnan(ranges[in_box]));
  EXPECT_EQ(ranges[in_box + 1], std::numeric_limits<float>::infinity());
  EXPECT_EQ(ranges[in_box + 2], -std::numeric_limits<float>::infinity());
  EXPECT_EQ(ranges[in_box + 3], 0.01f);
  for (int i : scene.box_beams)
    if (i < in_box || i > in_box + 3) EXPECT_FLOAT_EQ(ranges[i], scene.ranges[i]) << i;
  for (int i : scene.veil_beams) EXPECT_TRUE(std::isnan(ranges[i])) << i;
  std::vector<float> empty;
  EXPECT_EQ(filter.apply(empty, lidar.increment, lidar.range_min, lidar.range_max), 0u);
}

TEST(ShadowFilter, RemovesAVeilPointIsolatedAmongNoReturnBeams) {
  // A wall end at 3.4 m, then nothing within range; one mixed pixel at 3.7 m two beams further,
  // the beam between them beyond range (as the simulator produces when a veil range exceeds range_max).
  const Lidar& lidar = robotLidar();
  requireSceneInRange(3.4, 3.7);
  ASSERT_GT(lidar.beams, 342);
  std::vector<float> ranges(lidar.beams, std::numeric_limits<float>::infinity());
  for (int i = 300; i <= 340; ++i) ranges[i] = static_cast<float>(3.4 / std::cos((340 - i) * lidar.increment));
  ranges[340] = 3.4f;
  const float beyond = static_cast<float>(lidar.range_max + 0.6);
  ranges[341] = beyond;
  ranges[342] = 3.7f;
  ShadowFilter filter{ShadowFilterParams{}};
  filter.apply(ranges, lidar.increment, lidar.range_min, lidar.range_max);
  EXPECT_TRUE(std::isnan(ranges[342]));
  EXPECT_EQ(ranges[341], beyond);
  EXPECT_FLOAT_EQ(ranges[340], 3.4f);
}

TEST(ShadowFilter, RemovesTheShadowStartPointOnlyWhenAsked) {
  const Lidar& lidar = robotLidar();
  BoxScene scene = boxScene(2);
  ShadowFilterParams p;
  p.remove_shadow_start_point = true;
  std::vector<float> ranges = scene.ranges;
  ShadowFilter(p).apply(ranges, lidar.increment, lidar.range_min, lidar.range_max);
  // The box's edge beams start the shadow and go too.
  EXPECT_TRUE(std::isnan(ranges[scene.box_beams.front()]));
  EXPECT_TRUE(std::isnan(ranges[scene.box_beams.back()]));
}

TEST(ValidateParams, RejectsEachParameterOutsideItsRangeByName) {
  EXPECT_NO_THROW(carolo_filters::validateParams(ShadowFilterParams{}));
  ShadowFilterParams edges;  // the ends of every range are allowed
  edges.min_angle = 90.0;
  edges.max_angle = 90.0;
  edges.neighbors = 0;
  edges.window = 1000;
  EXPECT_NO_THROW(ShadowFilter{edges});

  const auto expectRejected = [](const ShadowFilterParams& p, const std::string& needle) {
    try {
      ShadowFilter filter(p);
      ADD_FAILURE() << "accepted, expected: " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  ShadowFilterParams p;
  p.min_angle = -5;
  expectRejected(p, "min_angle = -5 is outside [0, 90]");
  p = ShadowFilterParams{};
  p.min_angle = std::nan("");
  expectRejected(p, "min_angle = nan");
  p = ShadowFilterParams{};
  p.max_angle = 200;
  expectRejected(p, "max_angle = 200 is outside [90, 180]");
  p = ShadowFilterParams{};
  p.neighbors = -1;
  expectRejected(p, "neighbors = -1 is outside [0, 1000]");
  p = ShadowFilterParams{};
  p.window = 1001;
  expectRejected(p, "window = 1001 is outside [0, 1000]");
}
