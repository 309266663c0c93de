#include <carolo_costmap/observation_buffer.h>

#include <tf2/LinearMath/Transform.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>
#include <cstring>
#include <sstream>

namespace carolo_costmap {
ScanProjection projectScan(const sensor_msgs::LaserScan& scan, bool inf_is_valid) {
  ScanProjection out;
  out.hits.reserve(scan.ranges.size());
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    const double angle = scan.angle_min + i * static_cast<double>(scan.angle_increment);
    if (std::isnan(r)) {
      ++out.nan_count;
      continue;
    }
    if (std::isinf(r)) {
      if (inf_is_valid && r > 0.0)
        out.free_ends.push_back(
            ObservationPoint{scan.range_max * std::cos(angle), scan.range_max * std::sin(angle), 0.0});
      else
        ++out.out_of_limits_count;
      continue;
    }
    if (r < scan.range_min || r > scan.range_max) {
      ++out.out_of_limits_count;
      continue;
    }
    out.hits.push_back(ObservationPoint{r * std::cos(angle), r * std::sin(angle), 0.0});
  }
  return out;
}

namespace {
struct FieldReader {
  uint32_t offset = 0;
  uint8_t datatype = 0;

  double read(const uint8_t* point) const {
    if (datatype == sensor_msgs::PointField::FLOAT32) {
      float v;
      std::memcpy(&v, point + offset, sizeof(v));
      return v;
    }
    double v;
    std::memcpy(&v, point + offset, sizeof(v));
    return v;
  }
};

FieldReader findField(const sensor_msgs::PointCloud2& cloud, const std::string& name) {
  for (const auto& f : cloud.fields) {
    if (f.name != name) continue;
    if (f.datatype != sensor_msgs::PointField::FLOAT32 && f.datatype != sensor_msgs::PointField::FLOAT64)
      throw ObservationError("PointCloud2 field '" + name + "' is not FLOAT32/FLOAT64");
    const uint32_t size = f.datatype == sensor_msgs::PointField::FLOAT32 ? 4 : 8;
    if (f.offset + size > cloud.point_step)
      throw ObservationError("PointCloud2 field '" + name + "' lies beyond point_step");
    FieldReader reader;
    reader.offset = f.offset;
    reader.datatype = f.datatype;
    return reader;
  }
  throw ObservationError("PointCloud2 has no field '" + name + "'");
}
}  // namespace

std::vector<ObservationPoint> readCloudPoints(const sensor_msgs::PointCloud2& cloud, unsigned int& non_finite_count) {
  const FieldReader fx = findField(cloud, "x");
  const FieldReader fy = findField(cloud, "y");
  const FieldReader fz = findField(cloud, "z");
  const size_t n = static_cast<size_t>(cloud.width) * cloud.height;
  if (cloud.row_step < static_cast<size_t>(cloud.width) * cloud.point_step ||
      cloud.data.size() < static_cast<size_t>(cloud.row_step) * cloud.height) {
    std::ostringstream msg;
    msg << "PointCloud2 data holds " << cloud.data.size() << " bytes, fewer than height " << cloud.height
        << " x row_step " << cloud.row_step << " (width " << cloud.width << ", point_step " << cloud.point_step << ")";
    throw ObservationError(msg.str());
  }
  std::vector<ObservationPoint> points;
  points.reserve(n);
  non_finite_count = 0;
  for (uint32_t row = 0; row < cloud.height; ++row) {
    const uint8_t* p = cloud.data.data() + static_cast<size_t>(row) * cloud.row_step;
    for (uint32_t col = 0; col < cloud.width; ++col, p += cloud.point_step) {
      const ObservationPoint pt{fx.read(p), fy.read(p), fz.read(p)};
      if (!std::isfinite(pt.x) || !std::isfinite(pt.y) || !std::isfinite(pt.z)) {
        ++non_finite_count;
        continue;
      }
      points.push_back(pt);
    }
  }
  return points;
}

ObservationBuffer::ObservationBuffer(const std::string& topic_name, double observation_keep_time,
                                     double expected_update_rate, double min_obstacle_height,
                                     double max_obstacle_height, double obstacle_range, double raytrace_range,
                                     tf2_ros::Buffer& tf2_buffer, const std::string& global_frame,
                                     const std::string& sensor_frame, double tf_tolerance)
    : tf2_buffer_(tf2_buffer),
      observation_keep_time_(observation_keep_time),
      expected_update_rate_(expected_update_rate),
      last_updated_(ros::Time::now()),
      global_frame_(global_frame),
      sensor_frame_(sensor_frame),
      topic_name_(topic_name),
      min_obstacle_height_(min_obstacle_height),
      max_obstacle_height_(max_obstacle_height),
      obstacle_range_(obstacle_range),
      raytrace_range_(raytrace_range),
      tf_tolerance_(tf_tolerance) {}

void ObservationBuffer::bufferPoints(const std::vector<ObservationPoint>& points,
                                     const std::vector<ObservationPoint>& free_ends, const std::string& frame_id,
                                     const ros::Time& stamp) {
  const std::string& origin_frame = sensor_frame_.empty() ? frame_id : sensor_frame_;
  tf2::Transform points_to_global, origin_to_global;
  try {
    tf2::fromMsg(tf2_buffer_.lookupTransform(global_frame_, frame_id, stamp).transform, points_to_global);
    if (origin_frame == frame_id)
      origin_to_global = points_to_global;
    else
      tf2::fromMsg(tf2_buffer_.lookupTransform(global_frame_, origin_frame, stamp).transform, origin_to_global);
  } catch (const tf2::TransformException& ex) {
    throw ObservationError("no transform from '" + frame_id + "' to '" + global_frame_ + "': " + ex.what());
  }

  Observation obs;
  const tf2::Vector3 origin = origin_to_global.getOrigin();
  obs.origin = ObservationPoint{origin.x(), origin.y(), origin.z()};
  obs.obstacle_range = obstacle_range_;
  obs.raytrace_range = raytrace_range_;
  const tf2::Matrix3x3& rot = points_to_global.getBasis();
  const tf2::Vector3& trans = points_to_global.getOrigin();
  auto transform_into = [&](const std::vector<ObservationPoint>& in, std::vector<ObservationPoint>& out) {
    out.reserve(in.size());
    for (const auto& p : in) {
      const double z = rot[2][0] * p.x + rot[2][1] * p.y + rot[2][2] * p.z + trans.z();
      if (z < min_obstacle_height_ || z > max_obstacle_height_) continue;
      out.push_back(ObservationPoint{rot[0][0] * p.x + rot[0][1] * p.y + rot[0][2] * p.z + trans.x(),
                                     rot[1][0] * p.x + rot[1][1] * p.y + rot[1][2] * p.z + trans.y(), z});
    }
  };
  transform_into(points, obs.cloud);
  transform_into(free_ends, obs.free_ends);

  std::lock_guard<std::recursive_mutex> guard(mutex_);
  observation_list_.emplace_front(stamp, std::move(obs));
  last_updated_ = ros::Time::now();
  purgeStaleObservations();
}

std::string ObservationBuffer::bufferCloud(const sensor_msgs::PointCloud2& cloud) {
  unsigned int non_finite = 0;
  const std::vector<ObservationPoint> points = readCloudPoints(cloud, non_finite);
  bufferPoints(points, {}, cloud.header.frame_id, cloud.header.stamp);
  if (non_finite > 0 && cloud.is_dense) {
    std::ostringstream msg;
    msg << non_finite << " non-finite points dropped from a cloud marked is_dense";
    return msg.str();
  }
  return std::string();
}

std::string ObservationBuffer::bufferScan(const sensor_msgs::LaserScan& scan, bool inf_is_valid) {
  const ScanProjection projection = projectScan(scan, inf_is_valid);
  bufferPoints(projection.hits, projection.free_ends, scan.header.frame_id, scan.header.stamp);
  if (projection.nan_count > 0) {
    std::ostringstream msg;
    msg << projection.nan_count << " NaN ranges dropped";
    return msg.str();
  }
  return std::string();
}

void ObservationBuffer::getObservations(std::vector<Observation>& observations) {
  std::lock_guard<std::recursive_mutex> guard(mutex_);
  purgeStaleObservations();
  for (const auto& entry : observation_list_) observations.push_back(entry.second);
}

void ObservationBuffer::purgeStaleObservations() {
  if (observation_list_.empty()) return;
  if (observation_keep_time_ == ros::Duration(0.0)) {
    observation_list_.resize(1);
    return;
  }
  const ros::Time newest = observation_list_.front().first;
  for (auto it = observation_list_.begin(); it != observation_list_.end(); ++it) {
    if (newest - it->first > observation_keep_time_) {
      observation_list_.erase(it, observation_list_.end());
      return;
    }
  }
}

bool ObservationBuffer::isCurrent() const {
  if (expected_update_rate_ == ros::Duration(0.0)) return true;
  return (ros::Time::now() - last_updated_) <= expected_update_rate_;
}

void ObservationBuffer::resetLastUpdated() {
  last_updated_ = ros::Time::now();
}
}  // namespace carolo_costmap
