#include "carolo_slam/cloud_conversion.h"

#include <gtest/gtest.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>
#include <limits>

namespace carolo_slam {
namespace {

sensor_msgs::PointCloud2 xyzCloud(const std::vector<Eigen::Vector3f>& points) {
  sensor_msgs::PointCloud2 cloud;
  sensor_msgs::PointCloud2Modifier modifier(cloud);
  modifier.setPointCloud2FieldsByString(1, "xyz");
  modifier.resize(points.size());
  sensor_msgs::PointCloud2Iterator<float> x(cloud, "x"), y(cloud, "y"), z(cloud, "z");
  for (const auto& p : points) {
    *x = p.x();
    *y = p.y();
    *z = p.z();
    ++x, ++y, ++z;
  }
  return cloud;
}

TEST(CloudConversion, SplitsMarkingsByHeight) {
  // markfreespace's layout: markings on the road (z 0), lidar points at the scanner's height.
  const auto cloud = xyzCloud({{1, 0, 0}, {2, 0, 0.136f}, {3, 0, 0.01f}, {4, 0, 0.2f}});
  const CloudPoints out = extractPoints(cloud, Eigen::Isometry3d::Identity(), -1.0, 2.0, 0.05);
  ASSERT_EQ(out.markings.size(), 2u);
  ASSERT_EQ(out.points.size(), 2u);
  EXPECT_NEAR(out.markings[0].x(), 1.0, 1e-6);
  EXPECT_NEAR(out.markings[1].x(), 3.0, 1e-6);
  EXPECT_NEAR(out.points[0].x(), 2.0, 1e-6);
  EXPECT_NEAR(out.points[1].x(), 4.0, 1e-6);
  // Without a marking height every point is an obstacle, as before markings had a kind.
  EXPECT_EQ(extractPoints(cloud, Eigen::Isometry3d::Identity(), -1.0, 2.0).points.size(), 4u);
}

TEST(CloudConversion, ReadsTransformsAndFiltersPoints) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto cloud = xyzCloud({{1, 2, 0}, {nan, 0, 0}, {3, 4, 5}, {0.5f, -1, 0.2f}});
  Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
  shift.translation() = Eigen::Vector3d(0.1, 0.0, 0.0);
  const CloudPoints out = extractPoints(cloud, shift, -1.0, 2.0);
  EXPECT_TRUE(out.problem.empty());
  ASSERT_EQ(out.points.size(), 2u);
  EXPECT_NEAR(out.points[0].x(), 1.1, 1e-6);
  EXPECT_NEAR(out.points[1].y(), -1.0, 1e-6);
  EXPECT_EQ(out.non_finite_points, 1);
  EXPECT_EQ(out.outside_z_points, 1);
}

TEST(CloudConversion, NamesWhatIsWrong) {
  const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
  EXPECT_NE(extractPoints(xyzCloud({}), identity, -1, 2).problem.find("empty"), std::string::npos);

  auto missing = xyzCloud({{1, 2, 0}});
  missing.fields.pop_back();
  EXPECT_NE(extractPoints(missing, identity, -1, 2).problem.find("'z' is missing"), std::string::npos);

  auto truncated = xyzCloud({{1, 2, 0}, {2, 3, 0}});
  truncated.data.resize(truncated.data.size() - 3);
  EXPECT_NE(extractPoints(truncated, identity, -1, 2).problem.find("inconsistent size"), std::string::npos);

  auto bad_step = xyzCloud({{1, 2, 0}});
  bad_step.point_step = 6;
  bad_step.row_step = 6;
  bad_step.data.resize(6);
  EXPECT_NE(extractPoints(bad_step, identity, -1, 2).problem.find("does not fit point_step"), std::string::npos);

  auto integer = xyzCloud({{1, 2, 0}});
  integer.fields[0].datatype = sensor_msgs::PointField::INT32;
  EXPECT_NE(extractPoints(integer, identity, -1, 2).problem.find("not float32"), std::string::npos);

  auto big_endian = xyzCloud({{1, 2, 0}});
  big_endian.is_bigendian = true;
  EXPECT_FALSE(extractPoints(big_endian, identity, -1, 2).problem.empty());
}

}  // namespace
}  // namespace carolo_slam

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
