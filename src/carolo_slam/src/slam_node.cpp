// The ROS glue of carolo_slam: parameters, tf, topics, the background optimisation thread.
// The algorithms are in GraphSlam (ROS-free).

#include "carolo_slam/cloud_conversion.h"
#include "carolo_slam/graph_slam.h"
#include "carolo_slam/map_io.h"
#include "carolo_slam/ros_options.h"

#include <carolo_params/params.h>
#include <diagnostic_msgs/DiagnosticStatus.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <map_msgs/SaveMap.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

namespace carolo_slam {

namespace {

constexpr double kWarnPeriod = 5.0;  // s, throttle of the warnings about bad input
// A cloud older than the last one by more than this is a clock reset (a replayed bag, a restarted simulation);
// a smaller step back is a late cloud and is dropped.
constexpr double kClockResetThreshold = 1.0;

geometry_msgs::Quaternion yawToQuaternion(double yaw) {
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  geometry_msgs::Quaternion msg;
  msg.x = q.x();
  msg.y = q.y();
  msg.z = q.z();
  msg.w = q.w();
  return msg;
}

Pose2D toPose2D(const geometry_msgs::Transform& t) {
  return Pose2D(t.translation.x, t.translation.y, tf2::getYaw(t.rotation));
}

diagnostic_msgs::KeyValue keyValue(const std::string& key, const std::string& value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  kv.value = value;
  return kv;
}

template <typename T>
diagnostic_msgs::KeyValue keyValue(const std::string& key, T value) {
  std::ostringstream text;
  text << value;
  return keyValue(key, text.str());
}

}  // namespace

class SlamNode {
 public:
  SlamNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : nh_(nh),
        options_(readOptions(pnh)),
        slam_(options_),
        tf_buffer_(ros::Duration(30.0)),
        tf_listener_(tf_buffer_) {
    using carolo_params::read;
    using carolo_params::readInRange;
    const FrameSettings frames = readFrameSettings(pnh);
    map_frame_ = frames.map_frame;
    odom_frame_ = frames.odom_frame;
    published_frame_ = frames.published_frame;
    min_z_ = frames.min_z;
    max_z_ = frames.max_z;
    marking_max_z_ = frames.marking_max_z;
    // >= 20 Hz: consumers of map -> base_footprint must never wait for a scan
    const double transform_period = readInRange(pnh, "transform_publish_period_sec", 0.025, 0.001, 0.05);
    const double map_period = readInRange(pnh, "map_publish_period_sec", 1.0, 0.05, 3600.0);
    lookup_timeout_ = readInRange(pnh, "lookup_transform_timeout_sec", 0.2, 0.0, 10.0);
    const bool localization_only = read(pnh, "localization_only", false);
    const std::string map_file = read<std::string>(pnh, "map_file", "");
    const Pose2D initial(read(pnh, "initial_pose_x", 0.0), read(pnh, "initial_pose_y", 0.0),
                         readInRange(pnh, "initial_pose_yaw", 0.0, -M_PI, M_PI));
    if (localization_only) {
      if (map_file.empty()) {
        throw carolo_params::ParameterError("parameter '" + pnh.resolveName("map_file") +
                                            "' must name a map YAML when '" + pnh.resolveName("localization_only") +
                                            "' is true");
      }
      OccupancyMap map;
      std::string error;
      if (!loadMap(map_file, &map, &error)) {
        throw carolo_params::ParameterError("parameter '" + pnh.resolveName("map_file") + "' = " + map_file + ": " +
                                            error);
      }
      if (!slam_.loadMap(map)) {
        throw carolo_params::ParameterError("parameter '" + pnh.resolveName("map_file") + "' = " + map_file +
                                            ": the map has no occupied cell to localise on");
      }
      ROS_INFO("carolo_slam: localisation only on %s (%d x %d cells at %.3f m)", map_file.c_str(), map.width,
               map.height, map.resolution);
      slam_.setInitialPose(initial);
    }
    // While mapping, map and odom coincide at the start (map_to_odom is the identity until corrections).
    localization_only_ = localization_only;

    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
    pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("slam/pose", 5);
    status_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticStatus>("slam/status", 5);
    cloud_sub_ = nh_.subscribe("RoadPointCloud2", 5, &SlamNode::onCloud, this);
    initial_pose_sub_ = nh_.subscribe("initialpose", 1, &SlamNode::onInitialPose, this);
    save_map_srv_ = nh_.advertiseService("slam/save_map", &SlamNode::onSaveMap, this);
    tf_timer_ = nh_.createTimer(ros::Duration(transform_period), &SlamNode::publishTransform, this);
    map_timer_ = nh_.createTimer(ros::Duration(map_period), &SlamNode::publishMap, this);
    optimizer_ = std::thread([this] { optimizationLoop(); });
  }

  ~SlamNode() {
    running_ = false;
    wake_optimizer_.notify_all();
    if (optimizer_.joinable()) optimizer_.join();
  }

 private:
  void optimizationLoop() {
    std::unique_lock<std::mutex> lock(optimizer_mutex_);
    while (running_) {
      wake_optimizer_.wait_for(lock, std::chrono::milliseconds(100));
      if (!running_ || !slam_.optimizationPending()) continue;
      lock.unlock();
      const OptimizationSummary summary = slam_.runOptimization();
      ROS_DEBUG("carolo_slam: optimisation %d iterations, cost %.4g -> %.4g", summary.iterations, summary.initial_cost,
                summary.final_cost);
      lock.lock();
    }
  }

  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& cloud) {
    const auto start = std::chrono::steady_clock::now();
    const std::string topic = cloud_sub_.getTopic();
    const ros::Time stamp = cloud->header.stamp;
    if (!last_cloud_stamp_.isZero() && stamp < last_cloud_stamp_) {
      if ((last_cloud_stamp_ - stamp).toSec() > kClockResetThreshold) {
        ROS_WARN_THROTTLE(kWarnPeriod,
                          "carolo_slam: %s: time jumped back from %.3f to %.3f s; clearing tf and odometry",
                          topic.c_str(), last_cloud_stamp_.toSec(), stamp.toSec());
        tf_buffer_.clear();
        slam_.resetOdometry();
        last_cloud_stamp_ = stamp;  // the new time line starts here, whether or not this cloud is usable
      } else {
        ROS_WARN_THROTTLE(kWarnPeriod, "carolo_slam: %s: cloud at %.3f s is older than the last one (%.3f s); dropped",
                          topic.c_str(), stamp.toSec(), last_cloud_stamp_.toSec());
        return;
      }
    }
    geometry_msgs::TransformStamped odom_to_robot, robot_to_cloud;
    try {
      odom_to_robot = tf_buffer_.lookupTransform(odom_frame_, published_frame_, stamp, ros::Duration(lookup_timeout_));
      robot_to_cloud =
          tf_buffer_.lookupTransform(published_frame_, cloud->header.frame_id, stamp, ros::Duration(lookup_timeout_));
    } catch (const tf2::TransformException& error) {
      ROS_WARN_THROTTLE(kWarnPeriod, "carolo_slam: %s: no transform for the cloud at %.3f s in '%s': %s; cloud skipped",
                        topic.c_str(), stamp.toSec(), cloud->header.frame_id.c_str(), error.what());
      return;
    }
    const CloudPoints extracted =
        extractPoints(*cloud, tf2::transformToEigen(robot_to_cloud), min_z_, max_z_, marking_max_z_);
    if (!extracted.problem.empty()) {
      ROS_WARN_THROTTLE(kWarnPeriod, "carolo_slam: %s: cloud at %.3f s skipped: %s", topic.c_str(), stamp.toSec(),
                        extracted.problem.c_str());
      return;
    }
    if (extracted.non_finite_points > 0) {
      ROS_WARN_THROTTLE(kWarnPeriod, "carolo_slam: %s: %d of %u points are NaN/inf; dropped", topic.c_str(),
                        extracted.non_finite_points, cloud->width * cloud->height);
    }
    last_cloud_stamp_ = stamp;
    const ScanResult result =
        slam_.addScan(stamp.toSec(), toPose2D(odom_to_robot.transform), extracted.points, extracted.markings);
    const double processing_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (result.loop_closed) wake_optimizer_.notify_all();
    publishPose(stamp, result);
    publishStatus(result, processing_ms, topic);
  }

  void publishPose(const ros::Time& stamp, const ScanResult& result) {
    geometry_msgs::PoseWithCovarianceStamped msg;
    msg.header.stamp = stamp;
    msg.header.frame_id = map_frame_;
    msg.pose.pose.position.x = result.pose.x;
    msg.pose.pose.position.y = result.pose.y;
    msg.pose.pose.orientation = yawToQuaternion(result.pose.theta);
    const int index[3] = {0, 1, 5};  // x, y, yaw in the 6x6 row-major covariance
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) msg.pose.covariance[index[r] * 6 + index[c]] = result.covariance(r, c);
    msg.pose.covariance[2 * 6 + 2] = msg.pose.covariance[3 * 6 + 3] = msg.pose.covariance[4 * 6 + 4] = 1e6;
    pose_pub_.publish(msg);
  }

  void publishStatus(const ScanResult& result, double processing_ms, const std::string& topic) {
    const SlamStats stats = slam_.stats();
    diagnostic_msgs::DiagnosticStatus status;
    status.name = "carolo_slam";
    status.hardware_id = topic;
    status.level = result.matched ? diagnostic_msgs::DiagnosticStatus::OK : diagnostic_msgs::DiagnosticStatus::WARN;
    status.message = result.matched ? "matched" : "odometry prior kept: " + result.quality;
    status.values = {keyValue("mode", stats.mode == SlamMode::kMapping ? "mapping" : "localization"),
                     keyValue("matched", result.matched ? "true" : "false"),
                     keyValue("score", result.score),
                     keyValue("degeneracy", result.degeneracy),
                     keyValue("points", result.num_points),
                     keyValue("relocalized", result.relocalized ? "true" : "false"),
                     keyValue("loop_closed", result.loop_closed ? "true" : "false"),
                     keyValue("nodes", stats.num_nodes),
                     keyValue("submaps", stats.num_submaps),
                     keyValue("active_submaps", stats.num_active_submaps),
                     keyValue("constraints", stats.num_constraints),
                     keyValue("loop_closures", stats.num_loop_closures),
                     keyValue("optimizations", stats.num_optimizations),
                     keyValue("last_optimization_ms", stats.last_optimization_ms),
                     keyValue("processing_ms", processing_ms),
                     keyValue("grid_memory_mb", stats.grid_memory_bytes / 1e6)};
    status_pub_.publish(status);
  }

  void publishTransform(const ros::TimerEvent&) {
    const ros::Time now = ros::Time::now();
    if (now < last_transform_stamp_) last_transform_stamp_ = ros::Time();  // the clock was reset
    if (now.isZero() || now == last_transform_stamp_) return;              // tf2 refuses repeated stamps
    last_transform_stamp_ = now;
    const Pose2D map_to_odom = slam_.mapToOdom();
    geometry_msgs::TransformStamped msg;
    msg.header.stamp = now;
    msg.header.frame_id = map_frame_;
    msg.child_frame_id = odom_frame_;
    msg.transform.translation.x = map_to_odom.x;
    msg.transform.translation.y = map_to_odom.y;
    msg.transform.rotation = yawToQuaternion(map_to_odom.theta);
    tf_broadcaster_.sendTransform(msg);
  }

  nav_msgs::OccupancyGrid toMessage(const OccupancyMap& map) const {
    nav_msgs::OccupancyGrid msg;
    msg.header.stamp = ros::Time::now();
    msg.header.frame_id = map_frame_;
    msg.info.map_load_time = msg.header.stamp;
    msg.info.resolution = static_cast<float>(map.resolution);
    msg.info.width = map.width;
    msg.info.height = map.height;
    msg.info.origin.position.x = map.origin_x;
    msg.info.origin.position.y = map.origin_y;
    msg.info.origin.orientation = yawToQuaternion(map.origin_yaw);
    msg.data = map.data;
    return msg;
  }

  void publishMap(const ros::TimerEvent&) {
    const unsigned version = slam_.mapVersion();
    if (version == published_map_version_) return;
    const OccupancyMap map = slam_.buildMap();
    if (map.width == 0) return;
    published_map_version_ = version;
    map_pub_.publish(toMessage(map));
  }

  bool onSaveMap(map_msgs::SaveMap::Request& request, map_msgs::SaveMap::Response&) {
    std::string base = request.filename.data;
    for (const std::string suffix : {".yaml", ".pgm"}) {
      if (base.size() > suffix.size() && base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0) {
        base.resize(base.size() - suffix.size());
      }
    }
    if (base.empty()) {
      ROS_ERROR("carolo_slam: slam/save_map needs a file name (base path, .pgm and .yaml are added)");
      return false;
    }
    std::string error;
    if (!saveMap(slam_.buildMap(), base, &error)) {
      ROS_ERROR("carolo_slam: slam/save_map to %s failed: %s", base.c_str(), error.c_str());
      return false;
    }
    ROS_INFO("carolo_slam: map saved to %s.pgm and %s.yaml", base.c_str(), base.c_str());
    return true;
  }

  void onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
    if (!msg->header.frame_id.empty() && msg->header.frame_id != map_frame_) {
      ROS_WARN_THROTTLE(kWarnPeriod, "carolo_slam: initialpose in '%s', expected '%s'; ignored",
                        msg->header.frame_id.c_str(), map_frame_.c_str());
      return;
    }
    if (!localization_only_) {
      ROS_WARN_THROTTLE(kWarnPeriod,
                        "carolo_slam: initialpose ignored while mapping (the map is anchored at the start)");
      return;
    }
    const auto& p = msg->pose.pose;
    slam_.setInitialPose(Pose2D(p.position.x, p.position.y, tf2::getYaw(p.orientation)));
  }

  ros::NodeHandle nh_;
  SlamOptions options_;
  GraphSlam slam_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  std::string map_frame_, odom_frame_, published_frame_;
  double min_z_ = -1.0, max_z_ = 2.0, lookup_timeout_ = 0.2;
  double marking_max_z_ = -std::numeric_limits<double>::infinity();
  bool localization_only_ = false;
  ros::Publisher map_pub_, pose_pub_, status_pub_;
  ros::Subscriber cloud_sub_, initial_pose_sub_;
  ros::ServiceServer save_map_srv_;
  ros::Timer tf_timer_, map_timer_;
  ros::Time last_cloud_stamp_, last_transform_stamp_;
  unsigned published_map_version_ = 0;
  std::atomic<bool> running_{true};
  std::mutex optimizer_mutex_;
  std::condition_variable wake_optimizer_;
  std::thread optimizer_;
};

}  // namespace carolo_slam

int main(int argc, char** argv) {
  ros::init(argc, argv, "carolo_slam");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<carolo_slam::SlamNode> node;
  try {
    node = std::make_unique<carolo_slam::SlamNode>(nh, pnh);
  } catch (const carolo_params::ParameterError& error) {
    ROS_FATAL("carolo_slam: %s", error.what());
    return 1;
  }
  // The cloud callback, the tf timer and the map timer run in parallel (the tf keeps its rate during a scan).
  ros::AsyncSpinner spinner(3);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
