// Tests of the observation buffer (tf2 transforms without a ROS master) and of the obstacle and
// inflation plugins combined by a rolling LayeredCostmap. References: analytic geometry, brute force.
#include <gtest/gtest.h>

#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_ros/buffer.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <cmath>
#include <limits>
#include <set>

#include <carolo_costmap/footprint.h>
#include <carolo_costmap/footprint_params.h>
#include <carolo_costmap/inflation_layer.h>
#include <carolo_costmap/layered_costmap.h>
#include <carolo_costmap/observation_buffer.h>
#include <carolo_costmap/obstacle_layer.h>
#include <carolo_costmap/test_support.h>
#include <carolo_params/params.h>

using carolo_costmap::Costmap2D;
using carolo_costmap::FREE_SPACE;
using carolo_costmap::INSCRIBED_INFLATED_OBSTACLE;
using carolo_costmap::LETHAL_OBSTACLE;
using carolo_costmap::NO_INFORMATION;
using carolo_costmap::Observation;
using carolo_costmap::ObservationBuffer;
using carolo_costmap::ObservationError;
using carolo_costmap::test_support::makeTransform;

namespace {
sensor_msgs::LaserScan makeScan(const std::vector<float>& ranges, const ros::Time& stamp) {
  sensor_msgs::LaserScan scan;
  scan.header.frame_id = "laser";
  scan.header.stamp = stamp;
  scan.angle_min = -1.0f;
  scan.angle_increment = 0.25f;
  scan.angle_max = scan.angle_min + scan.angle_increment * (ranges.size() - 1);
  scan.range_min = 0.1f;
  scan.range_max = 5.0f;
  scan.ranges = ranges;
  return scan;
}

sensor_msgs::PointCloud2 makeCloud(const std::vector<std::array<float, 3>>& points, const ros::Time& stamp,
                                   bool with_z = true) {
  sensor_msgs::PointCloud2 cloud;
  cloud.header.frame_id = "base_footprint";
  cloud.header.stamp = stamp;
  sensor_msgs::PointCloud2Modifier modifier(cloud);
  if (with_z)
    modifier.setPointCloud2Fields(3, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32,
                                  "z", 1, sensor_msgs::PointField::FLOAT32);
  else
    modifier.setPointCloud2Fields(2, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1,
                                  sensor_msgs::PointField::FLOAT32);
  modifier.resize(points.size());
  sensor_msgs::PointCloud2Iterator<float> ix(cloud, "x"), iy(cloud, "y");
  for (const auto& p : points) {
    *ix = p[0];
    *iy = p[1];
    ++ix;
    ++iy;
  }
  if (with_z) {
    sensor_msgs::PointCloud2Iterator<float> iz(cloud, "z");
    for (const auto& p : points) {
      *iz = p[2];
      ++iz;
    }
  }
  cloud.is_dense = true;
  return cloud;
}

class BufferTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::Time::setNow(ros::Time(100.0));
    // Robot at (1, 2) facing +y; laser 0.1 m ahead and 0.2 m up.
    tf.setTransform(makeTransform("odom", "base_footprint", 1.0, 2.0, 0.0, M_PI / 2, ros::Time(0)), "test", true);
    tf.setTransform(makeTransform("base_footprint", "laser", 0.1, 0.0, 0.2, 0.0, ros::Time(0)), "test", true);
  }

  ObservationBuffer makeBuffer(double keep_time = 0.0, double min_h = 0.0, double max_h = 2.0) {
    return ObservationBuffer("scan", keep_time, 0.5, min_h, max_h, 3.5, 4.5, tf, "odom", "", 0.2);
  }

  tf2_ros::Buffer tf;
};
}  // namespace

TEST(ProjectScan, DropsInvalidRangesAndKeepsInfAsFreeEnds) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto scan = makeScan({1.0f, nan, inf, 0.05f, 6.0f, 2.0f, -inf}, ros::Time(1.0));
  const auto projection = carolo_costmap::projectScan(scan, true);
  ASSERT_EQ(projection.hits.size(), 2u);
  EXPECT_NEAR(projection.hits[0].x, std::cos(-1.0), 1e-6);
  EXPECT_NEAR(projection.hits[0].y, std::sin(-1.0), 1e-6);
  EXPECT_NEAR(projection.hits[1].x, 2.0 * std::cos(-1.0 + 5 * 0.25), 1e-5);
  EXPECT_NEAR(projection.hits[1].y, 2.0 * std::sin(-1.0 + 5 * 0.25), 1e-5);
  ASSERT_EQ(projection.free_ends.size(), 1u);
  EXPECT_NEAR(projection.free_ends[0].x, 5.0 * std::cos(-0.5), 1e-5);
  EXPECT_EQ(projection.nan_count, 1u);
  EXPECT_EQ(projection.out_of_limits_count, 3u);  // 0.05 < range_min, 6 > range_max, -inf
  EXPECT_TRUE(carolo_costmap::projectScan(scan, false).free_ends.empty());
}

TEST_F(BufferTest, ScanPointsAndOriginInTheGlobalFrame) {
  auto buffer = makeBuffer();
  const auto scan = makeScan({1.0f, 2.0f, std::numeric_limits<float>::quiet_NaN()}, ros::Time(99.9));
  EXPECT_EQ(buffer.bufferScan(scan, false), "1 NaN ranges dropped");
  std::vector<Observation> observations;
  buffer.getObservations(observations);
  ASSERT_EQ(observations.size(), 1u);
  const Observation& obs = observations[0];
  // Laser origin: base (0.1, 0, 0.2) -> odom (1 - 0, 2 + 0.1, 0.2).
  EXPECT_NEAR(obs.origin.x, 1.0, 1e-9);
  EXPECT_NEAR(obs.origin.y, 2.1, 1e-9);
  EXPECT_NEAR(obs.origin.z, 0.2, 1e-9);
  ASSERT_EQ(obs.cloud.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const double a = -1.0 + 0.25 * i, r = 1.0 + i;
    const double bx = 0.1 + r * std::cos(a), by = r * std::sin(a);
    EXPECT_NEAR(obs.cloud[i].x, 1.0 - by, 1e-6);
    EXPECT_NEAR(obs.cloud[i].y, 2.0 + bx, 1e-6);
    EXPECT_NEAR(obs.cloud[i].z, 0.2, 1e-6);
  }
  EXPECT_DOUBLE_EQ(obs.obstacle_range, 3.5);
  EXPECT_DOUBLE_EQ(obs.raytrace_range, 4.5);

  // With inf_is_valid an inf beam becomes a free end at range_max (5 m), in the global frame.
  buffer.bufferScan(makeScan({1.0f, std::numeric_limits<float>::infinity()}, ros::Time(99.95)), true);
  observations.clear();
  buffer.getObservations(observations);
  ASSERT_EQ(observations.size(), 1u);
  ASSERT_EQ(observations[0].cloud.size(), 1u);
  ASSERT_EQ(observations[0].free_ends.size(), 1u);
  const double a = -0.75, bx = 0.1 + 5.0 * std::cos(a), by = 5.0 * std::sin(a);
  EXPECT_NEAR(observations[0].free_ends[0].x, 1.0 - by, 1e-5);
  EXPECT_NEAR(observations[0].free_ends[0].y, 2.0 + bx, 1e-5);
}

TEST_F(BufferTest, MissingTransformIsAnErrorNamingTheFrames) {
  auto buffer = makeBuffer();
  auto scan = makeScan({1.0f}, ros::Time(99.9));
  scan.header.frame_id = "camera";
  try {
    buffer.bufferScan(scan, false);
    FAIL() << "accepted a scan without a transform";
  } catch (const ObservationError& e) {
    EXPECT_NE(std::string(e.what()).find("'camera'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'odom'"), std::string::npos) << e.what();
  }
  std::vector<Observation> observations;
  buffer.getObservations(observations);
  EXPECT_TRUE(observations.empty());
}

TEST_F(BufferTest, CloudFieldsHeightFilterAndErrors) {
  auto buffer = makeBuffer(0.0, 0.05, 0.5);
  const auto cloud =
      makeCloud({{1.0f, 0.0f, 0.1f}, {2.0f, 1.0f, 0.7f}, {0.5f, -0.5f, 0.0f}, {3.0f, 0.0f, 0.5f}}, ros::Time(99.0));
  EXPECT_EQ(buffer.bufferCloud(cloud), "");
  std::vector<Observation> observations;
  buffer.getObservations(observations);
  ASSERT_EQ(observations.size(), 1u);
  ASSERT_EQ(observations[0].cloud.size(), 2u);  // z 0.7 and z 0.0 are outside [0.05, 0.5]
  EXPECT_NEAR(observations[0].cloud[0].x, 1.0, 1e-6);
  EXPECT_NEAR(observations[0].cloud[0].y, 3.0, 1e-6);
  EXPECT_NEAR(observations[0].cloud[1].x, 1.0, 1e-6);
  EXPECT_NEAR(observations[0].cloud[1].y, 5.0, 1e-6);

  try {
    buffer.bufferCloud(makeCloud({{1.0f, 0.0f, 0.0f}}, ros::Time(99.0), false));
    FAIL() << "accepted a cloud without z";
  } catch (const ObservationError& e) {
    EXPECT_NE(std::string(e.what()).find("no field 'z'"), std::string::npos) << e.what();
  }
  auto truncated = makeCloud({{1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}}, ros::Time(99.0));
  truncated.data.resize(truncated.data.size() - 1);
  EXPECT_THROW(buffer.bufferCloud(truncated), ObservationError);

  auto with_nan = makeCloud({{1.0f, 0.0f, 0.1f}, {std::nanf(""), 0.0f, 0.1f}}, ros::Time(99.5));
  EXPECT_EQ(buffer.bufferCloud(with_nan), "1 non-finite points dropped from a cloud marked is_dense");
}

TEST_F(BufferTest, PersistenceAndCurrency) {
  auto latest_only = makeBuffer(0.0);
  auto persistent = makeBuffer(1.0);
  for (double t : {97.0, 98.7, 99.0, 99.6}) {
    latest_only.bufferScan(makeScan({1.0f}, ros::Time(t)), false);
    persistent.bufferScan(makeScan({1.0f}, ros::Time(t)), false);
  }
  std::vector<Observation> a, b;
  latest_only.getObservations(a);
  persistent.getObservations(b);
  EXPECT_EQ(a.size(), 1u);
  EXPECT_EQ(b.size(), 3u);  // 98.7, 99.0, 99.6 are within 1 s of the newest

  ros::Time::setNow(ros::Time(100.4));
  EXPECT_TRUE(persistent.isCurrent());  // last message at 100.0, expected every 0.5 s
  ros::Time::setNow(ros::Time(100.6));
  EXPECT_FALSE(persistent.isCurrent());
}

TEST(FootprintParams, XmlRpcListsAndErrors) {
  XmlRpc::XmlRpcValue value;
  value.setSize(3);
  for (int i = 0; i < 3; ++i) {
    value[i].setSize(2);
    value[i][0] = (i == 0) ? XmlRpc::XmlRpcValue(1) : XmlRpc::XmlRpcValue(0.5 * i);
    value[i][1] = -0.25 * i;
  }
  const auto fp = carolo_costmap::makeFootprintFromXMLRPC(value, "/c/footprint");
  ASSERT_EQ(fp.size(), 3u);
  EXPECT_DOUBLE_EQ(fp[0].x, 1.0);
  EXPECT_DOUBLE_EQ(fp[2].y, -0.5);

  XmlRpc::XmlRpcValue bad_point = value;
  bad_point[1][1] = "north";
  try {
    carolo_costmap::makeFootprintFromXMLRPC(bad_point, "/c/footprint");
    FAIL();
  } catch (const carolo_costmap::FootprintError& e) {
    EXPECT_NE(std::string(e.what()).find("/c/footprint': point 1: y is not a number"), std::string::npos) << e.what();
  }
  XmlRpc::XmlRpcValue triple = value;
  triple[2].setSize(3);
  triple[2][2] = 1.0;
  EXPECT_THROW(carolo_costmap::makeFootprintFromXMLRPC(triple, "/c/footprint"), carolo_costmap::FootprintError);
  XmlRpc::XmlRpcValue two;
  two.setSize(2);
  two[0] = value[0];
  two[1] = value[1];
  EXPECT_THROW(carolo_costmap::makeFootprintFromXMLRPC(two, "/c/footprint"), carolo_costmap::FootprintError);
  XmlRpc::XmlRpcValue number(3.0);
  EXPECT_THROW(carolo_costmap::makeFootprintFromXMLRPC(number, "/c/footprint"), carolo_costmap::FootprintError);
  XmlRpc::XmlRpcValue text("[[0.1, 0.1], [0.1, -0.1], [-0.1, 0.0]]");
  EXPECT_EQ(carolo_costmap::makeFootprintFromXMLRPC(text, "/c/footprint").size(), 3u);
}

TEST(Params, RangeErrorsNameTheParameter) {
  EXPECT_NO_THROW(carolo_params::checkRange("/c/resolution", 0.05, 1e-4, 100.0));
  EXPECT_NO_THROW(carolo_params::checkRange("/c/combination_method", 1, 0, 1));
  try {
    carolo_params::checkRange("/c/obstacle_layer/scan/obstacle_range", -2.5, 0.0, 1e9);
    FAIL();
  } catch (const carolo_params::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("'/c/obstacle_layer/scan/obstacle_range' = -2.5 is outside [0,"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(carolo_params::checkRange("/c/width", std::nan(""), 0.05, 1e5), carolo_params::ParameterError);
  EXPECT_THROW(carolo_params::checkRange("/c/combination_method", 2, 0, 1), carolo_params::ParameterError);
}

namespace {
// Obstacle + inflation layers on a 6 x 6 m rolling window without a parameter server or tf.
struct Stack : carolo_costmap::test_support::ObstacleInflationStack {
  Stack(double inflation_radius, double scaling)
      : ObstacleInflationStack({120, 120, 0.05, -3.0, -3.0}, inflation_radius, scaling, nullptr) {}
};

// Brute force: the cost a master cell must have given the master's lethal cells (costmap_2d formula).
void expectInflationAroundLethalCells(const Costmap2D& master, double inflation_radius, double inscribed,
                                      double scaling, const std::vector<unsigned char>& lower_costs) {
  std::vector<std::pair<int, int>> lethal;
  const int nx = master.getSizeInCellsX(), ny = master.getSizeInCellsY();
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x)
      if (master.getCost(x, y) == LETHAL_OBSTACLE) lethal.emplace_back(x, y);
  ASSERT_FALSE(lethal.empty());
  const double res = master.getResolution();
  const double cells = std::ceil(inflation_radius / res);
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      double d = 1e9;
      for (const auto& l : lethal) d = std::min(d, std::hypot(x - l.first, y - l.second));
      const unsigned char lower = lower_costs[y * nx + x];
      unsigned char expected = lower;
      if (d == 0.0)
        expected = LETHAL_OBSTACLE;
      else if (d <= cells) {
        const unsigned char c = d * res <= inscribed
                                    ? INSCRIBED_INFLATED_OBSTACLE
                                    : static_cast<unsigned char>(252.0 * std::exp(-scaling * (d * res - inscribed)));
        if (lower == NO_INFORMATION)
          expected = c >= INSCRIBED_INFLATED_OBSTACLE ? c : NO_INFORMATION;
        else
          expected = std::max(lower, c);
      }
      ASSERT_EQ(static_cast<int>(master.getCost(x, y)), static_cast<int>(expected)) << x << "," << y << " d=" << d;
    }
  }
}

Observation wallObservation(double ox, double oy, double wall_x, double half_width, double step) {
  Observation obs;
  obs.origin = {ox, oy, 0.2};
  obs.obstacle_range = 3.5;
  obs.raytrace_range = 4.5;
  for (double y = -half_width; y <= half_width + 1e-9; y += step) obs.cloud.push_back({wall_x, oy + y + 0.013, 0.2});
  return obs;
}
}  // namespace

// Obstacle + inflation through the rolling window: hits lethal, rays free, inflation as costmap_2d
// at brute-force distances, the wall stays put in the world while the robot moves, no outline.
TEST(Layers, ObstacleAndInflationInARollingWindow) {
  const double radius = 0.3, scaling = 10.0;
  Stack stack(radius, scaling);
  const double inscribed = stack.layered.getInscribedRadius();
  EXPECT_NEAR(inscribed, 0.1 * std::cos(M_PI / 16), 1e-12);

  // x off the cell boundaries (a point on one is ambiguous to within rounding).
  const Observation wall = wallObservation(0.0, 0.0, 1.213, 0.6, 0.02);
  stack.obstacles->addStaticObservation(wall, true, true);
  stack.layered.updateMap(0.0, 0.0, 0.0);
  stack.obstacles->clearStaticObservations(true, true);

  const Costmap2D& master = *stack.layered.getCostmap();
  // Hit cells lethal; the cells on each ray before the hit are free (or inflated near the wall).
  std::set<std::pair<unsigned int, unsigned int>> hits;
  for (const auto& p : wall.cloud) {
    unsigned int mx, my;
    ASSERT_TRUE(master.worldToMap(p.x, p.y, mx, my));
    hits.insert({mx, my});
    EXPECT_EQ(master.getCost(mx, my), LETHAL_OBSTACLE);
  }
  unsigned int cx, cy;
  ASSERT_TRUE(master.worldToMap(0.6, 0.013, cx, cy));
  EXPECT_EQ(master.getCost(cx, cy), FREE_SPACE);
  // Behind the wall nothing was seen: unknown.
  ASSERT_TRUE(master.worldToMap(2.0, 0.0, cx, cy));
  EXPECT_EQ(master.getCost(cx, cy), NO_INFORMATION);

  // Inflation against brute force: lower costs are what the obstacle layer wrote (lethal, free, unknown).
  std::vector<unsigned char> lower(120 * 120);
  const unsigned char* layer_cells = stack.obstacles->getCharMap();
  for (int i = 0; i < 120 * 120; ++i) lower[i] = layer_cells[i];
  expectInflationAroundLethalCells(master, radius, inscribed, scaling, lower);

  // Move the robot (no new observations): the wall stays at the same world cells, no border outline.
  for (const auto& pose : std::vector<std::pair<double, double>>{{0.41, -0.27}, {-0.93, 0.66}, {1.6, 1.1}}) {
    stack.layered.updateMap(pose.first, pose.second, 0.3);
    std::set<std::pair<unsigned int, unsigned int>> expected;
    for (const auto& p : wall.cloud) {
      unsigned int mx, my;
      if (master.worldToMap(p.x, p.y, mx, my)) expected.insert({mx, my});
    }
    for (unsigned int y = 0; y < 120; ++y)
      for (unsigned int x = 0; x < 120; ++x)
        ASSERT_EQ(master.getCost(x, y) == LETHAL_OBSTACLE, expected.count({x, y}) > 0)
            << x << "," << y << " at pose " << pose.first << "," << pose.second;
  }
}

// A vanished obstacle takes its inflation with it (the inflation bounds include the previous cycle's).
TEST(Layers, InflationDisappearsWithTheObstacle) {
  Stack stack(0.4, 5.0);
  stack.obstacles->addStaticObservation(wallObservation(0.0, 0.0, 1.0, 0.2, 0.02), true, false);
  stack.layered.updateMap(0.0, 0.0, 0.0);
  stack.obstacles->clearStaticObservations(true, false);
  const Costmap2D& master = *stack.layered.getCostmap();
  unsigned int mx, my;
  ASSERT_TRUE(master.worldToMap(0.85, 0.013, mx, my));
  EXPECT_GT(master.getCost(mx, my), FREE_SPACE);

  // A clearing scan through the wall position (hits farther away) removes the wall...
  Observation through = wallObservation(0.0, 0.0, 2.0, 0.4, 0.01);
  through.obstacle_range = 0.0;  // clear only
  stack.obstacles->addStaticObservation(through, false, true);
  stack.layered.updateMap(0.0, 0.0, 0.0);
  // ...and the inflation around it: nothing above FREE_SPACE is left in front of the old wall.
  for (double x = 0.5; x < 1.5; x += 0.05) {
    ASSERT_TRUE(master.worldToMap(x, 0.013, mx, my));
    EXPECT_EQ(master.getCost(mx, my), FREE_SPACE) << "x=" << x;
  }
}

TEST(Layers, FootprintClearingAndFreeEnds) {
  Stack stack(0.05, 10.0);
  Observation obs;
  obs.origin = {0.0, 0.0, 0.2};
  obs.obstacle_range = 3.0;
  obs.raytrace_range = 3.0;
  obs.cloud.push_back({0.02, 0.03, 0.1});    // a hit under the robot: footprint clearing removes it
  obs.free_ends.push_back({0.0, 1.0, 0.2});  // an inf ray: clears up to and including its end, marks nothing
  stack.obstacles->addStaticObservation(obs, true, true);
  stack.layered.updateMap(0.0, 0.0, 0.0);
  const Costmap2D& master = *stack.layered.getCostmap();
  unsigned int mx, my;
  ASSERT_TRUE(master.worldToMap(0.02, 0.03, mx, my));
  EXPECT_EQ(master.getCost(mx, my), FREE_SPACE);
  for (double y = 0.12; y <= 1.0; y += 0.05) {
    ASSERT_TRUE(master.worldToMap(0.0, y, mx, my));
    EXPECT_EQ(master.getCost(mx, my), FREE_SPACE) << "y=" << y;
  }
  for (unsigned int i = 0; i < 120 * 120; ++i) ASSERT_NE(master.getCharMap()[i], LETHAL_OBSTACLE);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::Time::init();
  return RUN_ALL_TESTS();
}
