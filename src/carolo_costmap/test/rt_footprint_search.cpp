// costmap_2d's footprint lookup (a gtest run by test/footprint_search.test, which needs a ROS master and sets
// the parameters): footprint and robot_radius are found with searchParam in the costmap's namespace and
// then in its parents; footprint_padding is the costmap's own. Expected vertices are computed by hand.
#include <gtest/gtest.h>

#include <ros/ros.h>
#include <tf2_ros/buffer.h>

#include <cmath>
#include <string>
#include <vector>

#include <carolo_costmap/costmap_2d_ros.h>
#include <carolo_costmap/footprint.h>
#include <carolo_costmap/footprint_params.h>
#include <carolo_costmap/inflation_layer.h>
#include <carolo_params/params.h>

namespace {
using Points = std::vector<geometry_msgs::Point>;

void expectVertices(const Points& actual, const std::vector<std::pair<double, double> >& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(actual[i].x, expected[i].first, 1e-12) << "vertex " << i;
    EXPECT_NEAR(actual[i].y, expected[i].second, 1e-12) << "vertex " << i;
  }
}

const std::vector<std::pair<double, double> > kDiamond = {{0.3, 0.0}, {0.0, 0.2}, {-0.3, 0.0}, {0.0, -0.2}};

TEST(FootprintSearch, OneParentFootprintServesBothCostmapsWithTheirOwnPadding) {
  tf2_ros::Buffer tf;
  // Costmap2DROS reads "~/<name>"; the footprint stands one level up, in the node's private namespace.
  ASSERT_TRUE(ros::NodeHandle("~").hasParam("footprint")) << "run by footprint_search.test";
  ASSERT_FALSE(ros::NodeHandle("~/local_costmap").hasParam("footprint"));
  carolo_costmap::Costmap2DROS local("local_costmap", tf);
  carolo_costmap::Costmap2DROS global("global_costmap", tf);
  expectVertices(local.getUnpaddedRobotFootprint(), kDiamond);
  expectVertices(global.getUnpaddedRobotFootprint(), kDiamond);
  // Padding 0.05 along each axis with the coordinate's sign; coordinates that are 0 stay 0.
  expectVertices(local.getRobotFootprint(), {{0.35, 0.0}, {0.0, 0.25}, {-0.35, 0.0}, {0.0, -0.25}});
  expectVertices(global.getRobotFootprint(), kDiamond);
  // The inscribed radius of the padded diamond: distance from the origin to the edge (0.35,0)-(0,0.25).
  EXPECT_NEAR(local.getLayeredCostmap()->getInscribedRadius(), 0.35 * 0.25 / std::hypot(0.35, 0.25), 1e-12);
}

TEST(ParentParameters, ACostmapLevelCostScalingFactorReachesTheInflationLayer) {
  tf2_ros::Buffer tf;
  carolo_costmap::Costmap2DROS costmap("copy_costmap", tf);
  const auto& plugins = *costmap.getLayeredCostmap()->getPlugins();
  ASSERT_EQ(plugins.size(), 1u);
  const auto inflation = boost::dynamic_pointer_cast<carolo_costmap::InflationLayer>(plugins[0]);
  ASSERT_TRUE(inflation);
  // costmap_2d's cost at 10 cells (0.5 m) with the costmap's factor 5 (the layer's own 10 is replaced):
  // 252 * exp(-5 * (0.5 - inscribed radius)); the unpadded diamond's inscribed radius is 0.3 * 0.2 / |(0.3, 0.2)|.
  const double inscribed = 0.3 * 0.2 / std::hypot(0.3, 0.2);
  EXPECT_NEAR(costmap.getLayeredCostmap()->getInscribedRadius(), inscribed, 1e-12);
  EXPECT_EQ(inflation->computeCost(10.0), static_cast<unsigned char>(252 * std::exp(-5.0 * (0.5 - inscribed))));
}

TEST(FootprintSearch, TheCostmapsOwnFootprintWins) {
  const auto found = carolo_costmap::readFootprintParams(ros::NodeHandle("/override_robot/costmap"));
  EXPECT_EQ(found.parameter, "/override_robot/costmap/footprint");
  EXPECT_TRUE(found.warning.empty());
  expectVertices(found.points, {{0.1, 0.1}, {0.1, -0.1}, {-0.1, -0.1}, {-0.1, 0.1}});
}

TEST(FootprintSearch, AParentsFootprintBeatsTheCostmapsRobotRadius) {
  const auto found = carolo_costmap::readFootprintParams(ros::NodeHandle("/mixed_robot/costmap"));
  EXPECT_EQ(found.parameter, "/mixed_robot/footprint");
  expectVertices(found.points, kDiamond);
}

TEST(FootprintSearch, AnEmptyFootprintStringMeansTheRadiusFoundUpTheTree) {
  const auto found = carolo_costmap::readFootprintParams(ros::NodeHandle("/radius_robot/costmap"));
  EXPECT_EQ(found.parameter, "/radius_robot/robot_radius");
  EXPECT_TRUE(found.warning.empty());
  ASSERT_EQ(found.points.size(), 16u);
  for (size_t i = 0; i < found.points.size(); ++i)
    EXPECT_NEAR(std::hypot(found.points[i].x, found.points[i].y), 0.2, 1e-12) << "vertex " << i;
  EXPECT_NEAR(found.points[0].x, 0.2, 1e-12);
  EXPECT_NEAR(found.points[0].y, 0.0, 1e-12);
}

TEST(FootprintSearch, ABadRadiusUpTheTreeIsAnErrorNamingIt) {
  try {
    carolo_costmap::readFootprintParams(ros::NodeHandle("/bad_radius_robot/costmap"));
    FAIL() << "no error for robot_radius -0.2";
  } catch (const carolo_params::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("parameter '/bad_radius_robot/robot_radius' = -0.2 is outside [0, 100]"),
              std::string::npos)
        << e.what();
  }
}

TEST(FootprintSearch, NoFootprintAnywhereWarnsAndUsesTheDocumentedDefault) {
  const auto found = carolo_costmap::readFootprintParams(ros::NodeHandle("/bare_robot/costmap"));
  EXPECT_TRUE(found.parameter.empty());
  EXPECT_NE(found.warning.find("'footprint'"), std::string::npos) << found.warning;
  EXPECT_NE(found.warning.find("'robot_radius'"), std::string::npos) << found.warning;
  EXPECT_NE(found.warning.find("/bare_robot/costmap"), std::string::npos) << found.warning;
  EXPECT_NE(found.warning.find("default robot_radius 0.46 m"), std::string::npos) << found.warning;
  ASSERT_EQ(found.points.size(), 16u);
  EXPECT_NEAR(found.points[0].x, 0.46, 1e-12);
  EXPECT_NEAR(found.points[0].y, 0.0, 1e-12);
}
}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "footprint_search");
  ros::NodeHandle keep_alive;  // keeps the node's connection to the master for the whole run
  return RUN_ALL_TESTS();
}
