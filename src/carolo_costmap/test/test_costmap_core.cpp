// Unit tests of the ROS-free cores: the grid, rolling windows, raytracing, inflation, footprints,
// bounds of the layered update. References are brute force or closed form, never the code under test.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include <carolo_costmap/cost_values.h>
#include <carolo_costmap/costmap_2d.h>
#include <carolo_costmap/costmap_2d_publisher.h>
#include <carolo_costmap/costmap_layer.h>
#include <carolo_costmap/footprint.h>
#include <carolo_costmap/inflation.h>
#include <carolo_costmap/layered_costmap.h>
#include <carolo_costmap/obstacle_grid.h>

using carolo_costmap::Costmap2D;
using carolo_costmap::FREE_SPACE;
using carolo_costmap::INSCRIBED_INFLATED_OBSTACLE;
using carolo_costmap::LETHAL_OBSTACLE;
using carolo_costmap::NO_INFORMATION;

namespace {
// A world-anchored cell key: the integer cell of a point on the infinite lattice that all windows share.
std::pair<long, long> latticeCell(double wx, double wy, double anchor_x, double anchor_y, double resolution) {
  return {std::lround(std::floor((wx - anchor_x) / resolution)), std::lround(std::floor((wy - anchor_y) / resolution))};
}

// The cells of the Bresenham line from (x0, y0) to (x1, y1), excluding (x1, y1), written in closed form:
// after i steps along the major axis the minor axis has advanced floor((i·|d_minor| + |d_major|/2) / |d_major|).
std::vector<std::pair<int, int>> closedFormLine(int x0, int y0, int x1, int y1) {
  std::vector<std::pair<int, int>> cells;
  const int dx = x1 - x0, dy = y1 - y0;
  const int adx = std::abs(dx), ady = std::abs(dy);
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  if (adx >= ady) {
    for (int i = 0; i < adx; ++i) cells.emplace_back(x0 + sx * i, y0 + sy * ((i * ady + adx / 2) / adx));
  } else {
    for (int i = 0; i < ady; ++i) cells.emplace_back(x0 + sx * ((i * adx + ady / 2) / ady), y0 + sy * i);
  }
  return cells;
}

class OffsetCollector {
 public:
  explicit OffsetCollector(std::vector<unsigned int>& offsets) : offsets_(offsets) {}
  void operator()(unsigned int offset) { offsets_.push_back(offset); }

 private:
  std::vector<unsigned int>& offsets_;
};

carolo_costmap::WorldBounds boundsOf(double& min_x, double& min_y, double& max_x, double& max_y) {
  min_x = min_y = 1e30;
  max_x = max_y = -1e30;
  return carolo_costmap::WorldBounds{&min_x, &min_y, &max_x, &max_y};
}
}  // namespace

TEST(Costmap2D, AccessorsAndCoordinates) {
  Costmap2D map(40, 30, 0.1, -1.0, 2.0, 7);
  EXPECT_EQ(map.getSizeInCellsX(), 40u);
  EXPECT_EQ(map.getSizeInCellsY(), 30u);
  EXPECT_DOUBLE_EQ(map.getSizeInMetersX(), 4.0);
  EXPECT_DOUBLE_EQ(map.getSizeInMetersY(), 3.0);
  EXPECT_DOUBLE_EQ(map.getResolution(), 0.1);
  EXPECT_DOUBLE_EQ(map.getOriginX(), -1.0);
  EXPECT_DOUBLE_EQ(map.getOriginY(), 2.0);
  EXPECT_EQ(map.getDefaultValue(), 7);
  for (unsigned int i = 0; i < 40 * 30; ++i) ASSERT_EQ(map.getCharMap()[i], 7);

  for (unsigned int mx = 0; mx < 40; mx += 3) {
    for (unsigned int my = 0; my < 30; my += 4) {
      double wx, wy;
      map.mapToWorld(mx, my, wx, wy);
      EXPECT_NEAR(wx, -1.0 + (mx + 0.5) * 0.1, 1e-12);
      EXPECT_NEAR(wy, 2.0 + (my + 0.5) * 0.1, 1e-12);
      unsigned int bx, by;
      ASSERT_TRUE(map.worldToMap(wx, wy, bx, by));
      EXPECT_EQ(bx, mx);
      EXPECT_EQ(by, my);
      const unsigned int index = map.getIndex(mx, my);
      EXPECT_EQ(index, my * 40 + mx);
      map.indexToCells(index, bx, by);
      EXPECT_EQ(bx, mx);
      EXPECT_EQ(by, my);
    }
  }
  unsigned int mx, my;
  EXPECT_FALSE(map.worldToMap(-1.0001, 2.5, mx, my));
  EXPECT_FALSE(map.worldToMap(3.0, 2.5, mx, my));  // x == origin + size is outside
  EXPECT_FALSE(map.worldToMap(0.0, 5.0, mx, my));
  EXPECT_FALSE(map.worldToMap(std::nan(""), 2.5, mx, my));
  int ix, iy;
  map.worldToMapEnforceBounds(-100.0, 1e30, ix, iy);
  EXPECT_EQ(ix, 0);
  EXPECT_EQ(iy, 29);
  map.worldToMapNoBounds(-1.25, 1.95, ix, iy);
  EXPECT_EQ(ix, -3);
  EXPECT_EQ(iy, -1);

  map.setCost(5, 6, 42);
  EXPECT_EQ(map.getCost(5, 6), 42);
  Costmap2D copy(map);
  EXPECT_EQ(copy.getCost(5, 6), 42);
  EXPECT_EQ(copy.getSizeInCellsX(), 40u);
  EXPECT_EQ(map.cellDistance(0.25), 3u);
  EXPECT_EQ(map.cellDistance(0.3), 3u);
}

TEST(Costmap2D, ResetMapClearsExactlyTheWindow) {
  Costmap2D map(20, 10, 0.05, 0.0, 0.0, 3);
  std::fill(map.getCharMap(), map.getCharMap() + 200, 99);
  map.resetMap(4, 2, 9, 7);
  for (unsigned int y = 0; y < 10; ++y)
    for (unsigned int x = 0; x < 20; ++x)
      EXPECT_EQ(map.getCost(x, y), (x >= 4 && x < 9 && y >= 2 && y < 7) ? 3 : 99) << x << "," << y;
  map.resizeMap(7, 5, 0.2, 1.0, 1.0);
  EXPECT_EQ(map.getSizeInCellsX(), 7u);
  for (unsigned int i = 0; i < 35; ++i) EXPECT_EQ(map.getCharMap()[i], 3);
}

// The rolling window keeps every marked world point at the same world cell, across moves that are
// negative, fractional, larger than the window, and repeated.
TEST(Costmap2D, UpdateOriginKeepsWorldAnchoredCells) {
  const double res = 0.05;
  const unsigned int nx = 60, ny = 45;
  const double anchor_x = -1.3, anchor_y = 0.7;
  Costmap2D map(nx, ny, res, anchor_x, anchor_y, NO_INFORMATION);
  std::mt19937 rng(7);
  std::set<std::pair<long, long>> marked;  // the reference: marked lattice cells still inside the window

  const std::vector<std::pair<double, double>> moves = {{0.37, -0.12},    {-0.051, 0.049}, {-1.234, -0.777},
                                                        {0.0249, 0.0251}, {2.1, 1.3},      {-0.5, 0.9},
                                                        {5.0, -4.0},      {-0.013, -0.0},  {-0.26, 0.31}};
  for (const auto& move : moves) {
    // Mark some random world points inside the current window.
    std::uniform_real_distribution<double> ux(map.getOriginX(), map.getOriginX() + map.getSizeInMetersX() - 1e-6);
    std::uniform_real_distribution<double> uy(map.getOriginY(), map.getOriginY() + map.getSizeInMetersY() - 1e-6);
    for (int k = 0; k < 25; ++k) {
      const double wx = ux(rng), wy = uy(rng);
      unsigned int mx, my;
      ASSERT_TRUE(map.worldToMap(wx, wy, mx, my));
      map.setCost(mx, my, LETHAL_OBSTACLE);
      marked.insert(latticeCell(wx, wy, anchor_x, anchor_y, res));
    }

    map.updateOrigin(map.getOriginX() + move.first, map.getOriginY() + move.second);

    // The origin stays on the lattice and moved by the request, to within one cell.
    const double ox_cells = (map.getOriginX() - anchor_x) / res;
    const double oy_cells = (map.getOriginY() - anchor_y) / res;
    EXPECT_NEAR(ox_cells, std::round(ox_cells), 1e-6);
    EXPECT_NEAR(oy_cells, std::round(oy_cells), 1e-6);

    // Forget reference cells that left the window, then compare every cell.
    const long cx0 = std::lround(ox_cells), cy0 = std::lround(oy_cells);
    std::set<std::pair<long, long>> still;
    for (const auto& c : marked)
      if (c.first >= cx0 && c.first < cx0 + static_cast<long>(nx) && c.second >= cy0 &&
          c.second < cy0 + static_cast<long>(ny))
        still.insert(c);
    marked.swap(still);
    for (unsigned int my = 0; my < ny; ++my) {
      for (unsigned int mx = 0; mx < nx; ++mx) {
        double wx, wy;
        map.mapToWorld(mx, my, wx, wy);
        const bool expected = marked.count(latticeCell(wx, wy, anchor_x, anchor_y, res)) > 0;
        ASSERT_EQ(map.getCost(mx, my), expected ? LETHAL_OBSTACLE : NO_INFORMATION)
            << "cell " << mx << "," << my << " after move " << move.first << "," << move.second;
      }
    }
  }
}

TEST(Raytrace, BresenhamMatchesClosedFormAndStaysOnTheLine) {
  Costmap2D map(101, 101, 0.05, 0.0, 0.0);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> cell(0, 100);
  for (int trial = 0; trial < 2000; ++trial) {
    const int x0 = cell(rng), y0 = cell(rng), x1 = cell(rng), y1 = cell(rng);
    std::vector<unsigned int> offsets;
    map.raytraceLine(OffsetCollector(offsets), x0, y0, x1, y1);
    const auto expected = closedFormLine(x0, y0, x1, y1);
    ASSERT_EQ(offsets.size(), expected.size());
    for (size_t i = 0; i < offsets.size(); ++i) {
      unsigned int mx, my;
      map.indexToCells(offsets[i], mx, my);
      ASSERT_EQ(static_cast<int>(mx), expected[i].first);
      ASSERT_EQ(static_cast<int>(my), expected[i].second);
      // Geometric check: the cell centre is within half a cell (along the minor axis) of the ideal line.
      const double dx = x1 - x0, dy = y1 - y0;
      if (std::abs(dx) >= std::abs(dy))
        EXPECT_LE(std::abs(my - (y0 + dy * (static_cast<double>(mx) - x0) / dx)), 0.5 + 1e-9);
      else
        EXPECT_LE(std::abs(mx - (x0 + dx * (static_cast<double>(my) - y0) / dy)), 0.5 + 1e-9);
      if (i > 0) {
        unsigned int px, py;
        map.indexToCells(offsets[i - 1], px, py);
        EXPECT_LE(std::abs(static_cast<int>(mx) - static_cast<int>(px)), 1);
        EXPECT_LE(std::abs(static_cast<int>(my) - static_cast<int>(py)), 1);
      }
    }
  }
}

// A scan's rays clear exactly the union of the cells between the sensor and each hit (hit excluded),
// and marking sets exactly the hit cells within obstacle_range.
TEST(Raytrace, FreespaceClearingMatchesBruteForceLines) {
  const double res = 0.05;
  Costmap2D map(120, 120, res, -3.0, -3.0, LETHAL_OBSTACLE);
  carolo_costmap::Observation obs;
  obs.origin = {0.013, -0.021, 0.2};
  obs.raytrace_range = 10.0;
  obs.obstacle_range = 2.0;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), range(0.1, 2.8);
  for (int i = 0; i < 200; ++i) {
    const double a = angle(rng), r = range(rng);
    obs.cloud.push_back({obs.origin.x + r * std::cos(a), obs.origin.y + r * std::sin(a), 0.1});
  }
  double min_x, min_y, max_x, max_y;
  ASSERT_TRUE(carolo_costmap::raytraceFreespace(map, obs, boundsOf(min_x, min_y, max_x, max_y)));

  std::set<std::pair<int, int>> expected_free;
  unsigned int ox, oy;
  ASSERT_TRUE(map.worldToMap(obs.origin.x, obs.origin.y, ox, oy));
  for (const auto& p : obs.cloud) {
    unsigned int ex, ey;
    ASSERT_TRUE(map.worldToMap(p.x, p.y, ex, ey));
    for (const auto& c : closedFormLine(ox, oy, ex, ey)) expected_free.insert(c);
  }
  for (unsigned int y = 0; y < 120; ++y)
    for (unsigned int x = 0; x < 120; ++x)
      ASSERT_EQ(map.getCost(x, y), expected_free.count({x, y}) ? FREE_SPACE : LETHAL_OBSTACLE) << x << "," << y;
  // The bounds cover everything cleared.
  for (const auto& c : expected_free) {
    double wx, wy;
    map.mapToWorld(c.first, c.second, wx, wy);
    EXPECT_GE(wx, min_x - res);
    EXPECT_LE(wx, max_x + res);
    EXPECT_GE(wy, min_y - res);
    EXPECT_LE(wy, max_y + res);
  }

  // Marking: exactly the hits closer (3D) than obstacle_range.
  std::fill(map.getCharMap(), map.getCharMap() + 120 * 120, FREE_SPACE);
  carolo_costmap::markObservation(map, obs, 2.0, boundsOf(min_x, min_y, max_x, max_y));
  std::set<std::pair<unsigned int, unsigned int>> expected_marked;
  for (const auto& p : obs.cloud) {
    const double d =
        std::sqrt(std::pow(p.x - obs.origin.x, 2) + std::pow(p.y - obs.origin.y, 2) + std::pow(p.z - obs.origin.z, 2));
    unsigned int mx, my;
    if (d < obs.obstacle_range && map.worldToMap(p.x, p.y, mx, my)) expected_marked.insert({mx, my});
  }
  ASSERT_FALSE(expected_marked.empty());
  for (unsigned int y = 0; y < 120; ++y)
    for (unsigned int x = 0; x < 120; ++x)
      ASSERT_EQ(map.getCost(x, y), expected_marked.count({x, y}) ? LETHAL_OBSTACLE : FREE_SPACE);
}

TEST(Raytrace, RaytraceRangeLimitsClearing) {
  const double res = 0.1;
  Costmap2D map(100, 10, res, 0.0, 0.0, LETHAL_OBSTACLE);
  carolo_costmap::Observation obs;
  obs.origin = {0.05, 0.55, 0.0};
  obs.raytrace_range = 2.0;
  obs.cloud.push_back({8.05, 0.55, 0.0});
  double a, b, c, d;
  ASSERT_TRUE(carolo_costmap::raytraceFreespace(map, obs, boundsOf(a, b, c, d)));
  for (unsigned int x = 0; x < 100; ++x) EXPECT_EQ(map.getCost(x, 5), x < 20 ? FREE_SPACE : LETHAL_OBSTACLE) << x;
  EXPECT_NEAR(c, 2.05, 1e-9);
}

// Rays and hits beyond the window clear up to the border and never mark the border (no lethal outline).
TEST(Raytrace, PointsOutsideTheWindowLeaveNoOutline) {
  const double res = 0.05;
  Costmap2D map(60, 60, res, -1.5, -1.5, NO_INFORMATION);
  carolo_costmap::Observation obs;
  obs.origin = {0.0, 0.0, 0.0};
  obs.raytrace_range = 20.0;
  obs.obstacle_range = 20.0;
  for (int i = 0; i < 360; ++i)
    obs.cloud.push_back({5.0 * std::cos(i * M_PI / 180), 5.0 * std::sin(i * M_PI / 180), 0.0});
  double a, b, c, d;
  ASSERT_TRUE(carolo_costmap::raytraceFreespace(map, obs, boundsOf(a, b, c, d)));
  EXPECT_EQ(carolo_costmap::markObservation(map, obs, 2.0, boundsOf(a, b, c, d)), 0u);
  for (unsigned int i = 0; i < 60 * 60; ++i) ASSERT_NE(map.getCharMap()[i], LETHAL_OBSTACLE);
  // The rays reached the border: the border cells straight along the axes are cleared.
  unsigned int mx, my;
  ASSERT_TRUE(map.worldToMap(1.49, 0.0, mx, my));
  EXPECT_EQ(map.getCost(mx, my), FREE_SPACE);
  ASSERT_TRUE(map.worldToMap(0.0, -1.5, mx, my));
  EXPECT_EQ(map.getCost(mx, my), FREE_SPACE);
}

TEST(Raytrace, SensorOutsideTheGridClearsNothing) {
  Costmap2D map(10, 10, 0.1, 0.0, 0.0, LETHAL_OBSTACLE);
  carolo_costmap::Observation obs;
  obs.origin = {-1.0, 0.5, 0.0};
  obs.cloud.push_back({0.5, 0.5, 0.0});
  double a, b, c, d;
  EXPECT_FALSE(carolo_costmap::raytraceFreespace(map, obs, boundsOf(a, b, c, d)));
  for (unsigned int i = 0; i < 100; ++i) ASSERT_EQ(map.getCharMap()[i], LETHAL_OBSTACLE);
}

namespace {
// costmap_2d's inflation cost written out independently of the code under test.
unsigned char referenceCost(double distance_cells, double res, double inscribed, double scaling) {
  if (distance_cells == 0.0) return 254;
  if (distance_cells * res <= inscribed) return 253;
  return static_cast<unsigned char>(252.0 * std::exp(-scaling * (distance_cells * res - inscribed)));
}

struct InflationCase {
  double res, radius, inscribed, scaling;
  unsigned char background;
  bool inflate_unknown;
};

std::ostream& operator<<(std::ostream& os, const InflationCase& c) {
  return os << "res " << c.res << " radius " << c.radius << " inscribed " << c.inscribed << " scaling " << c.scaling
            << " background " << static_cast<int>(c.background) << " inflate_unknown " << c.inflate_unknown;
}
}  // namespace

class InflationTest : public ::testing::TestWithParam<InflationCase> {};

TEST_P(InflationTest, MatchesCostmap2dFormulaAtBruteForceDistances) {
  const InflationCase p = GetParam();
  const unsigned int nx = 70, ny = 55;
  Costmap2D map(nx, ny, p.res, 0.3, -0.2, p.background);
  std::mt19937 rng(static_cast<unsigned int>(p.radius * 1000 + p.scaling));
  std::uniform_int_distribution<unsigned int> ux(0, nx - 1), uy(0, ny - 1);
  std::vector<std::pair<int, int>> lethal;
  for (int i = 0; i < 12; ++i) {
    const unsigned int x = ux(rng), y = uy(rng);
    map.setCost(x, y, LETHAL_OBSTACLE);
    lethal.emplace_back(x, y);
  }
  // A few pre-existing costs that inflation must only raise, never lower.
  std::vector<std::tuple<unsigned int, unsigned int, unsigned char>> preset;
  for (int i = 0; i < 30; ++i) {
    const unsigned int x = ux(rng), y = uy(rng);
    if (map.getCost(x, y) == LETHAL_OBSTACLE) continue;
    const unsigned char v = static_cast<unsigned char>(1 + (i * 37) % 250);
    map.setCost(x, y, v);
    preset.emplace_back(x, y, v);
  }
  Costmap2D before(map);

  carolo_costmap::Inflater inflater;
  inflater.configure(p.res, p.radius, p.inscribed, p.scaling, p.inflate_unknown);
  // Written window: a sub-rectangle, so sources outside it must still reach into it.
  const int wx0 = 9, wy0 = 7, wx1 = 61, wy1 = 44;
  inflater.inflate(map, wx0, wy0, wx1, wy1);

  const double cell_radius = std::max(0.0, std::ceil(p.radius / p.res));
  for (unsigned int y = 0; y < ny; ++y) {
    for (unsigned int x = 0; x < nx; ++x) {
      const unsigned char old_cost = before.getCost(x, y);
      const bool in_window = static_cast<int>(x) >= wx0 && static_cast<int>(x) < wx1 && static_cast<int>(y) >= wy0 &&
                             static_cast<int>(y) < wy1;
      double best = 1e9;
      for (const auto& l : lethal)
        best = std::min(best, std::hypot(static_cast<double>(x) - l.first, static_cast<double>(y) - l.second));
      unsigned char expected = old_cost;
      if (in_window && best <= cell_radius) {
        const unsigned char cost = referenceCost(best, p.res, p.inscribed, p.scaling);
        if (old_cost == NO_INFORMATION)
          expected = (p.inflate_unknown ? cost > 0 : cost >= 253) ? cost : old_cost;
        else
          expected = std::max(old_cost, cost);
      }
      ASSERT_EQ(static_cast<int>(map.getCost(x, y)), static_cast<int>(expected))
          << "cell " << x << "," << y << " distance " << best << " cells";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, InflationTest,
                         ::testing::Values(InflationCase{0.05, 0.55, 0.1, 10.0, FREE_SPACE, false},
                                           InflationCase{0.05, 0.05, 0.1, 10.0, FREE_SPACE, false},
                                           InflationCase{0.1, 1.0, 0.25, 3.0, FREE_SPACE, false},
                                           InflationCase{0.05, 0.6, 0.0, 5.0, NO_INFORMATION, false},
                                           InflationCase{0.05, 0.6, 0.12, 5.0, NO_INFORMATION, true},
                                           InflationCase{0.025, 0.4, 0.2, 0.0, FREE_SPACE, false}));

TEST(Inflation, ComputeCostValues) {
  carolo_costmap::Inflater inflater;
  inflater.configure(0.05, 0.55, 0.1, 10.0, false);
  EXPECT_EQ(inflater.computeCost(0.0), LETHAL_OBSTACLE);
  EXPECT_EQ(inflater.computeCost(2.0), INSCRIBED_INFLATED_OBSTACLE);  // 0.10 m == inscribed radius
  EXPECT_EQ(inflater.computeCost(3.0), static_cast<unsigned char>(252 * std::exp(-10.0 * 0.05)));
  EXPECT_EQ(inflater.cellInflationRadius(), 11u);
  // Monotone non-increasing with distance.
  for (double d = 0.5; d < 12.0; d += 0.25) EXPECT_LE(inflater.computeCost(d + 0.25), inflater.computeCost(d));
}

TEST(Footprint, ParsesValidStrings) {
  const auto fp = carolo_costmap::parseFootprintString("[[0.1, 0.2], [-0.3,0.4],[ -1 , -2 ], [3e-1, -0.25]]");
  ASSERT_EQ(fp.size(), 4u);
  EXPECT_DOUBLE_EQ(fp[0].x, 0.1);
  EXPECT_DOUBLE_EQ(fp[1].y, 0.4);
  EXPECT_DOUBLE_EQ(fp[2].x, -1.0);
  EXPECT_DOUBLE_EQ(fp[3].x, 0.3);
  std::vector<geometry_msgs::Point> out;
  EXPECT_TRUE(carolo_costmap::makeFootprintFromString("[[1,1],[1,-1],[-1,-1],[-1,1]]", out));
  EXPECT_EQ(out.size(), 4u);
}

TEST(Footprint, ParseErrorsNameTheParameterAndTheDefect) {
  struct Bad {
    const char* text;
    const char* needle;
  };
  const std::vector<Bad> bad = {
      {"", "expected '['"},
      {"[[1,1],[2,2]]", "at least 3 points"},
      {"[[1,1],[2,2],[3]]", "expected ','"},
      {"[[1,1],[2,x],[3,3]]", "point 1: y is not a number"},
      {"[[1,1],[2,2],[3,3]] junk", "unexpected text"},
      {"[[1,1],[2,2],[3,3,3]]", "point 2 has more than 2 coordinates"},
      {"[[1,1],[2,2],[3,3]", "expected ']'"},
      {"[[1,1],[2,2],[nan,3]]", "point 2 is not finite"},
      {"[]", "at least 3 points"},
  };
  for (const auto& b : bad) {
    try {
      carolo_costmap::parseFootprintString(b.text, "/move_base/local_costmap/footprint");
      ADD_FAILURE() << "accepted " << b.text;
    } catch (const carolo_costmap::FootprintError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("/move_base/local_costmap/footprint"), std::string::npos) << what;
      EXPECT_NE(what.find(b.needle), std::string::npos) << "for '" << b.text << "': " << what;
    }
  }
  std::vector<geometry_msgs::Point> out;
  EXPECT_FALSE(carolo_costmap::makeFootprintFromString("[[1,1]]", out));
}

TEST(Footprint, RadiiPaddingAndTransform) {
  std::vector<geometry_msgs::Point> square =
      carolo_costmap::parseFootprintString("[[0.2,0.1],[0.2,-0.1],[-0.2,-0.1],[-0.2,0.1]]");
  double min_d, max_d;
  carolo_costmap::calculateMinAndMaxDistances(square, min_d, max_d);
  EXPECT_NEAR(min_d, 0.1, 1e-12);
  EXPECT_NEAR(max_d, std::hypot(0.2, 0.1), 1e-12);
  carolo_costmap::padFootprint(square, 0.05);
  carolo_costmap::calculateMinAndMaxDistances(square, min_d, max_d);
  EXPECT_NEAR(min_d, 0.15, 1e-12);
  EXPECT_NEAR(max_d, std::hypot(0.25, 0.15), 1e-12);

  const auto round = carolo_costmap::makeFootprintFromRadius(0.1);
  carolo_costmap::calculateMinAndMaxDistances(round, min_d, max_d);
  EXPECT_NEAR(max_d, 0.1, 1e-12);
  EXPECT_NEAR(min_d, 0.1 * std::cos(M_PI / 16), 1e-12);  // apothem of the 16-gon

  std::vector<geometry_msgs::Point> moved;
  carolo_costmap::transformFootprint(1.0, 2.0, M_PI / 2, square, moved);
  ASSERT_EQ(moved.size(), 4u);
  EXPECT_NEAR(moved[0].x, 1.0 - 0.15, 1e-12);
  EXPECT_NEAR(moved[0].y, 2.0 + 0.25, 1e-12);
}

// costmap_2d's padFootprint: each coordinate moves by the padding with its sign, a 0 stays 0.
TEST(Footprint, PaddingKeepsVerticesOnTheAxes) {
  std::vector<geometry_msgs::Point> diamond =
      carolo_costmap::parseFootprintString("[[0.3,0],[0,0.2],[-0.3,0],[0,-0.2]]");
  carolo_costmap::padFootprint(diamond, 0.05);
  const double expected[4][2] = {{0.35, 0.0}, {0.0, 0.25}, {-0.35, 0.0}, {0.0, -0.25}};
  ASSERT_EQ(diamond.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(diamond[i].x, expected[i][0]) << "vertex " << i;
    EXPECT_DOUBLE_EQ(diamond[i].y, expected[i][1]) << "vertex " << i;
  }
  // Still symmetric: the padded diamond is not skewed.
  EXPECT_DOUBLE_EQ(diamond[0].x, -diamond[2].x);
  EXPECT_DOUBLE_EQ(diamond[1].y, -diamond[3].y);

  // A negative padding shrinks along the same directions; a vertex at the origin does not move.
  std::vector<geometry_msgs::Point> triangle = carolo_costmap::parseFootprintString("[[0,0],[0.4,0.2],[0.4,-0.2]]");
  carolo_costmap::padFootprint(triangle, -0.1);
  EXPECT_EQ(triangle[0].x, 0.0);
  EXPECT_EQ(triangle[0].y, 0.0);
  EXPECT_DOUBLE_EQ(triangle[1].x, 0.3);
  EXPECT_DOUBLE_EQ(triangle[1].y, 0.1);
  EXPECT_DOUBLE_EQ(triangle[2].y, -0.1);
}

TEST(Footprint, PaddingTheDefaultRoundFootprint) {
  // costmap_2d's default: robot_radius 0.46 (a 16-gon, vertex k at angle k * 22.5 deg), padding 0.01.
  std::vector<geometry_msgs::Point> round = carolo_costmap::makeFootprintFromRadius(0.46);
  carolo_costmap::padFootprint(round, 0.01);
  ASSERT_EQ(round.size(), 16u);
  // Vertex 0 lies on the x axis: it moves outwards along x only, to (0.47, 0) (not (0.47, 0.01)).
  EXPECT_DOUBLE_EQ(round[0].x, 0.47);
  EXPECT_EQ(round[0].y, 0.0);
  // Vertex 2 at 45 deg: 0.46 * sqrt(2) / 2 + 0.01 on both axes.
  EXPECT_NEAR(round[2].x, 0.46 * std::sqrt(0.5) + 0.01, 1e-12);
  EXPECT_NEAR(round[2].y, 0.46 * std::sqrt(0.5) + 0.01, 1e-12);
  // Vertex 6 at 135 deg: (-(0.46 * sqrt(2) / 2 + 0.01), 0.46 * sqrt(2) / 2 + 0.01).
  EXPECT_NEAR(round[6].x, -(0.46 * std::sqrt(0.5) + 0.01), 1e-12);
  EXPECT_NEAR(round[6].y, 0.46 * std::sqrt(0.5) + 0.01, 1e-12);
  // Vertex 4 at 90 deg: y = 0.47 (its x, 0.46 * cos(pi / 2) = 2.8e-17, is not exactly 0 in floating point).
  EXPECT_DOUBLE_EQ(round[4].y, 0.47);
  EXPECT_DOUBLE_EQ(round[12].y, -0.47);
}

TEST(Footprint, ConvexPolygonCostFillsTheCellsInside) {
  Costmap2D map(40, 40, 0.05, -1.0, -1.0, LETHAL_OBSTACLE);
  const auto square = carolo_costmap::parseFootprintString("[[0.3,0.2],[0.3,-0.2],[-0.3,-0.2],[-0.3,0.2]]");
  ASSERT_TRUE(map.setConvexPolygonCost(square, FREE_SPACE));
  for (unsigned int y = 0; y < 40; ++y) {
    for (unsigned int x = 0; x < 40; ++x) {
      double wx, wy;
      map.mapToWorld(x, y, wx, wy);
      // Strictly inside by more than a cell: must be cleared; farther than a cell outside: must stay.
      if (std::abs(wx) < 0.3 - 0.05 && std::abs(wy) < 0.2 - 0.05) {
        EXPECT_EQ(map.getCost(x, y), FREE_SPACE) << wx << "," << wy;
      }
      if (std::abs(wx) > 0.3 + 0.05 || std::abs(wy) > 0.2 + 0.05) {
        EXPECT_EQ(map.getCost(x, y), LETHAL_OBSTACLE) << wx << "," << wy;
      }
    }
  }
}

TEST(Publisher, CostTranslationAsCostmap2d) {
  EXPECT_EQ(carolo_costmap::costToOccupancy(0), 0);
  EXPECT_EQ(carolo_costmap::costToOccupancy(253), 99);
  EXPECT_EQ(carolo_costmap::costToOccupancy(254), 100);
  EXPECT_EQ(carolo_costmap::costToOccupancy(255), -1);
  EXPECT_EQ(carolo_costmap::costToOccupancy(1), 1);
  EXPECT_EQ(carolo_costmap::costToOccupancy(252), 98);
  for (int c = 1; c < 252; ++c) {
    EXPECT_LE(carolo_costmap::costToOccupancy(c), carolo_costmap::costToOccupancy(c + 1));
    EXPECT_GE(carolo_costmap::costToOccupancy(c), 1);
    EXPECT_LE(carolo_costmap::costToOccupancy(c), 98);
  }
  Costmap2D map(4, 3, 1.0, 0.0, 0.0, 0);
  map.setCost(1, 2, 254);
  map.setCost(3, 0, 255);
  std::vector<int8_t> data;
  carolo_costmap::fillOccupancyData(map, 1, 0, 4, 3, data);
  ASSERT_EQ(data.size(), 9u);
  EXPECT_EQ(data[2], -1);   // (3, 0)
  EXPECT_EQ(data[6], 100);  // (1, 2)
}

namespace {
/** A layer that marks fixed world points and reports fixed extra bounds, to drive LayeredCostmap. */
class WorldPointLayer : public carolo_costmap::CostmapLayer {
 public:
  std::vector<std::pair<double, double>> points;
  double extra_min_x = 1e30, extra_min_y = 1e30, extra_max_x = -1e30, extra_max_y = -1e30;

  void onInitialize() override {
    enabled_ = true;
    current_ = true;
    default_value_ = NO_INFORMATION;
    matchSize();
  }
  void updateBounds(double robot_x, double robot_y, double, double* min_x, double* min_y, double* max_x,
                    double* max_y) override {
    if (layered_costmap_->isRolling()) updateOrigin(robot_x - getSizeInMetersX() / 2, robot_y - getSizeInMetersY() / 2);
    for (const auto& p : points) {
      unsigned int mx, my;
      if (worldToMap(p.first, p.second, mx, my)) {
        setCost(mx, my, LETHAL_OBSTACLE);
        touch(p.first, p.second, min_x, min_y, max_x, max_y);
      }
    }
    if (extra_min_x <= extra_max_x && extra_min_y <= extra_max_y) {
      touch(extra_min_x, extra_min_y, min_x, min_y, max_x, max_y);
      touch(extra_max_x, extra_max_y, min_x, min_y, max_x, max_y);
    }
  }
  void updateCosts(Costmap2D& master, int min_i, int min_j, int max_i, int max_j) override {
    updateWithMax(master, min_i, min_j, max_i, max_j);
  }
};
}  // namespace

// Through LayeredCostmap with a rolling window: marked world points stay at their world cells,
// and nothing lethal appears at the window border that is not a real point.
TEST(LayeredCostmap, RollingWindowKeepsWorldCellsWithoutBorderOutline) {
  carolo_costmap::LayeredCostmap layered("odom", true, true);
  layered.resizeMap(80, 80, 0.05, 0.0, 0.0);
  auto layer = boost::make_shared<WorldPointLayer>();
  layered.addPlugin(layer);
  layer->initialize(&layered, "points", nullptr);
  // Off the cell boundaries of the lattice: a point exactly on one is ambiguous to within rounding.
  layer->points = {{0.51, 0.33}, {-0.77, 1.02}, {1.91, -1.69}, {0.012, -0.013}};

  const std::vector<std::pair<double, double>> poses = {{0.0, 0.0},    {0.33, -0.12}, {-1.05, 0.77},
                                                        {-0.026, 0.5}, {2.5, -2.0},   {0.1, 0.1}};
  for (const auto& pose : poses) {
    layered.updateMap(pose.first, pose.second, 0.0);
    const Costmap2D& master = *layered.getCostmap();
    // The window is centred on the robot to within a cell.
    EXPECT_NEAR(master.getOriginX() + master.getSizeInMetersX() / 2, pose.first, 0.05 + 1e-9);
    EXPECT_NEAR(master.getOriginY() + master.getSizeInMetersY() / 2, pose.second, 0.05 + 1e-9);
    std::set<std::pair<unsigned int, unsigned int>> expected;
    for (const auto& p : layer->points) {
      unsigned int mx, my;
      if (master.worldToMap(p.first, p.second, mx, my)) expected.insert({mx, my});
    }
    for (unsigned int y = 0; y < 80; ++y)
      for (unsigned int x = 0; x < 80; ++x)
        ASSERT_EQ(master.getCost(x, y) == LETHAL_OBSTACLE, expected.count({x, y}) > 0)
            << "cell " << x << "," << y << " at pose " << pose.first << "," << pose.second;
  }
}

// The master window reset and written each cycle is exactly the union of the layers' bounds, in cells.
TEST(LayeredCostmap, UpdateBoundsGiveTheWrittenWindow) {
  carolo_costmap::LayeredCostmap layered("map", false, false);
  layered.resizeMap(100, 50, 0.1, -5.0, -2.0);
  auto layer = boost::make_shared<WorldPointLayer>();
  layered.addPlugin(layer);
  layer->initialize(&layered, "points", nullptr);

  // Nothing touched: nothing written.
  std::fill(layered.getCostmap()->getCharMap(), layered.getCostmap()->getCharMap() + 5000, 77);
  layered.updateMap(0.0, 0.0, 0.0);
  unsigned int x0, xn, y0, yn;
  layered.getBounds(&x0, &xn, &y0, &yn);
  EXPECT_EQ(xn, x0);
  for (unsigned int i = 0; i < 5000; ++i) ASSERT_EQ(layered.getCostmap()->getCharMap()[i], 77);

  layer->extra_min_x = -1.23;
  layer->extra_min_y = 0.31;
  layer->extra_max_x = 2.07;
  layer->extra_max_y = 1.49;
  layered.updateMap(0.0, 0.0, 0.0);
  layered.getBounds(&x0, &xn, &y0, &yn);
  // Cells containing the corners, inclusive of the max corner: floor((w - origin) / res) (+1 for the end).
  EXPECT_EQ(x0, static_cast<unsigned int>(std::floor((-1.23 + 5.0) / 0.1)));
  EXPECT_EQ(xn, static_cast<unsigned int>(std::floor((2.07 + 5.0) / 0.1)) + 1);
  EXPECT_EQ(y0, static_cast<unsigned int>(std::floor((0.31 + 2.0) / 0.1)));
  EXPECT_EQ(yn, static_cast<unsigned int>(std::floor((1.49 + 2.0) / 0.1)) + 1);
  const Costmap2D& master = *layered.getCostmap();
  for (unsigned int y = 0; y < 50; ++y)
    for (unsigned int x = 0; x < 100; ++x)
      ASSERT_EQ(master.getCost(x, y), (x >= x0 && x < xn && y >= y0 && y < yn) ? FREE_SPACE : 77);
  double minx, miny, maxx, maxy;
  layered.getUpdatedBounds(minx, miny, maxx, maxy);
  EXPECT_DOUBLE_EQ(minx, -1.23);
  EXPECT_DOUBLE_EQ(maxy, 1.49);

  // Bounds beyond the grid are clamped to it.
  layer->extra_min_x = -1e6;
  layer->extra_max_y = 1e6;
  layered.updateMap(0.0, 0.0, 0.0);
  layered.getBounds(&x0, &xn, &y0, &yn);
  EXPECT_EQ(x0, 0u);
  EXPECT_EQ(yn, 50u);
}

TEST(LayeredCostmap, FootprintRadii) {
  carolo_costmap::LayeredCostmap layered("map", false, false);
  layered.setFootprint(carolo_costmap::parseFootprintString("[[0.3,0.1],[0.3,-0.1],[-0.1,-0.1],[-0.1,0.1]]"));
  EXPECT_NEAR(layered.getInscribedRadius(), 0.1, 1e-12);
  EXPECT_NEAR(layered.getCircumscribedRadius(), std::hypot(0.3, 0.1), 1e-12);
  EXPECT_TRUE(layered.isCurrent());
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
