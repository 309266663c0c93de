#include "carolo_slam/cloud_conversion.h"

#include <sensor_msgs/PointField.h>

#include <cmath>
#include <cstring>

namespace carolo_slam {

namespace {

struct FieldReader {
  uint32_t offset = 0;
  uint8_t datatype = 0;
  double read(const uint8_t* point) const {
    if (datatype == sensor_msgs::PointField::FLOAT32) {
      float value;
      std::memcpy(&value, point + offset, sizeof(value));
      return value;
    }
    double value;
    std::memcpy(&value, point + offset, sizeof(value));
    return value;
  }
};

std::string findField(const sensor_msgs::PointCloud2& cloud, const std::string& name, FieldReader* reader) {
  for (const auto& field : cloud.fields) {
    if (field.name != name) continue;
    if (field.datatype != sensor_msgs::PointField::FLOAT32 && field.datatype != sensor_msgs::PointField::FLOAT64) {
      return "field '" + name + "' is not float32/float64 (datatype " + std::to_string(field.datatype) + ")";
    }
    const uint32_t size = field.datatype == sensor_msgs::PointField::FLOAT32 ? 4 : 8;
    if (static_cast<uint64_t>(field.offset) + size > cloud.point_step) {
      return "field '" + name + "' at offset " + std::to_string(field.offset) + " does not fit point_step " +
             std::to_string(cloud.point_step);
    }
    reader->offset = field.offset;
    reader->datatype = field.datatype;
    return "";
  }
  return "field '" + name + "' is missing";
}

}  // namespace

CloudPoints extractPoints(const sensor_msgs::PointCloud2& cloud, const Eigen::Isometry3d& target_from_cloud,
                          double min_z, double max_z, double marking_max_z) {
  CloudPoints out;
  const uint64_t num_points = static_cast<uint64_t>(cloud.width) * cloud.height;
  if (num_points == 0) {
    out.problem = "the cloud is empty";
    return out;
  }
  if (cloud.is_bigendian) {
    out.problem = "big-endian clouds are not supported";
    return out;
  }
  FieldReader x, y, z;
  for (const auto& [name, reader] : {std::pair<const char*, FieldReader*>{"x", &x}, {"y", &y}, {"z", &z}}) {
    out.problem = findField(cloud, name, reader);
    if (!out.problem.empty()) return out;
  }
  const uint64_t row_bytes = static_cast<uint64_t>(cloud.width) * cloud.point_step;
  if (cloud.point_step == 0 || cloud.row_step < row_bytes ||
      static_cast<uint64_t>(cloud.row_step) * cloud.height != cloud.data.size()) {
    out.problem = "inconsistent size: width " + std::to_string(cloud.width) + " x height " +
                  std::to_string(cloud.height) + ", point_step " + std::to_string(cloud.point_step) + ", row_step " +
                  std::to_string(cloud.row_step) + ", but " + std::to_string(cloud.data.size()) + " data bytes";
    return out;
  }
  out.points.reserve(num_points);
  for (uint32_t row = 0; row < cloud.height; ++row) {
    const uint8_t* row_data = cloud.data.data() + static_cast<size_t>(row) * cloud.row_step;
    for (uint32_t col = 0; col < cloud.width; ++col) {
      const uint8_t* point = row_data + static_cast<size_t>(col) * cloud.point_step;
      const Eigen::Vector3d p(x.read(point), y.read(point), z.read(point));
      if (!p.allFinite()) {
        ++out.non_finite_points;
        continue;
      }
      const Eigen::Vector3d q = target_from_cloud * p;
      if (q.z() < min_z || q.z() > max_z) {
        ++out.outside_z_points;
        continue;
      }
      (q.z() <= marking_max_z ? out.markings : out.points).emplace_back(q.x(), q.y());
    }
  }
  return out;
}

}  // namespace carolo_slam
