#ifndef CAROLO_SLAM_CLOUD_CONVERSION_H_
#define CAROLO_SLAM_CLOUD_CONVERSION_H_

#include <sensor_msgs/PointCloud2.h>
#include <Eigen/Geometry>

#include <limits>
#include <string>
#include <vector>

namespace carolo_slam {

/** The usable points of a cloud, and what was wrong with it. */
struct CloudPoints {
  std::vector<Eigen::Vector2d> points;    // x, y in the target frame (obstacles: everything above marking_max_z)
  std::vector<Eigen::Vector2d> markings;  // x, y of the points at or below marking_max_z (road markings)
  int non_finite_points = 0;              // NaN / inf, dropped
  int outside_z_points = 0;               // outside [min_z, max_z] in the target frame, dropped
  std::string problem;                    // non-empty: the cloud cannot be used at all
};

/**
 * Checks a PointCloud2 (float32 or float64 x, y, z fields inside point_step, little-endian, data size
 * consistent with width, height, point_step and row_step) and returns its points transformed by
 * target_from_cloud, projected to the plane, with z filtered. A malformed cloud gives a problem, never a throw.
 */
CloudPoints extractPoints(const sensor_msgs::PointCloud2& cloud, const Eigen::Isometry3d& target_from_cloud,
                          double min_z, double max_z, double marking_max_z = -std::numeric_limits<double>::infinity());

}  // namespace carolo_slam

#endif  // CAROLO_SLAM_CLOUD_CONVERSION_H_
