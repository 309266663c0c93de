// slam_offline: the SLAM core on a recorded bag, one cloud after the other on one thread, as fast as the
// core runs (the background optimisation runs inline when it is due). Writes every cloud's pose in the
// map and the processing time to a JSON file, for the trajectory error and the offline real-time factor.
//
//   rosrun carolo_slam slam_offline _bag:=run.bag _output:=slam.json  (plus slam.yaml's parameters)

#include "carolo_slam/cloud_conversion.h"
#include "carolo_slam/graph_slam.h"
#include "carolo_slam/map_io.h"
#include "carolo_slam/ros_options.h"

#include <carolo_params/params.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2/utils.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_msgs/TFMessage.h>

#include <ctime>
#include <fstream>
#include <iomanip>
#include <stdexcept>
#include <string>
#include <vector>

namespace carolo_slam {
namespace {

struct OfflineSettings {
  std::string bag;
  std::string output;
  std::string cloud_topic;
  std::string map_output;  // base path of the final map (map_server format); empty: none
  double end_time = 0.0;   // s: clouds stamped later are not used (0: the whole bag)
};

struct CloudOutcome {
  double stamp = 0.0;
  ScanResult result;
  double cpu_ms = 0.0;          // this cloud's SLAM work (with an optimisation that fell due)
  double grid_memory_mb = 0.0;  // the submaps' grids after it
};

// rosbag record stores a relative topic name as given: "RoadPointCloud2" and "/RoadPointCloud2" are one topic.
std::vector<std::string> bothSpellings(const std::string& topic) {
  const std::string bare = !topic.empty() && topic[0] == '/' ? topic.substr(1) : topic;
  return {bare, "/" + bare};
}

double cpuSeconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

// Every transform of the bag: clouds need the odometry at their own stamps, which a bag may hold later.
void loadTransforms(const rosbag::Bag& bag, tf2::BufferCore* buffer) {
  std::vector<std::string> topics = bothSpellings("tf");
  for (const auto& t : bothSpellings("tf_static")) topics.push_back(t);
  rosbag::View view(bag, rosbag::TopicQuery(topics));
  for (const rosbag::MessageInstance& m : view) {
    const auto tf = m.instantiate<tf2_msgs::TFMessage>();
    if (!tf) continue;
    const bool is_static = m.getTopic() == "/tf_static" || m.getTopic() == "tf_static";
    for (const auto& t : tf->transforms) buffer->setTransform(t, "bag", is_static);
  }
}

class OfflineRun {
 public:
  OfflineRun(const SlamOptions& options, const FrameSettings& frames) : slam_(options), frames_(frames) {}

  // False (and a reason) if the cloud could not be used; the counts say why clouds were skipped.
  bool add(const sensor_msgs::PointCloud2& cloud, const tf2::BufferCore& tf, CloudOutcome* out, double* cpu) {
    geometry_msgs::TransformStamped odom_to_robot, robot_to_cloud;
    try {
      odom_to_robot = tf.lookupTransform(frames_.odom_frame, frames_.published_frame, cloud.header.stamp);
      robot_to_cloud = tf.lookupTransform(frames_.published_frame, cloud.header.frame_id, cloud.header.stamp);
    } catch (const tf2::TransformException&) {
      ++skipped_no_transform_;
      return false;
    }
    const double start = cpuSeconds();
    const CloudPoints points = extractPoints(cloud, tf2::transformToEigen(robot_to_cloud), frames_.min_z, frames_.max_z,
                                             frames_.marking_max_z);
    if (!points.problem.empty()) {
      ++skipped_malformed_;
      return false;
    }
    const auto& t = odom_to_robot.transform;
    out->stamp = cloud.header.stamp.toSec();
    out->result = slam_.addScan(out->stamp, Pose2D(t.translation.x, t.translation.y, tf2::getYaw(t.rotation)),
                                points.points, points.markings);
    if (slam_.optimizationPending()) slam_.runOptimization();
    const double used = cpuSeconds() - start;
    *cpu += used;
    out->cpu_ms = 1e3 * used;
    out->grid_memory_mb = slam_.stats().grid_memory_bytes / 1e6;
    return true;
  }

  const GraphSlam& slam() const { return slam_; }
  int skippedNoTransform() const { return skipped_no_transform_; }
  int skippedMalformed() const { return skipped_malformed_; }

 private:
  GraphSlam slam_;
  FrameSettings frames_;
  int skipped_no_transform_ = 0;
  int skipped_malformed_ = 0;
};

void writeJson(const std::string& path, const std::vector<CloudOutcome>& outcomes, const OfflineRun& run, double cpu,
               double first, double last) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  const SlamStats stats = run.slam().stats();
  const double duration = last - first;
  out << std::setprecision(10) << "{\n  \"clouds\": " << outcomes.size()
      << ",\n  \"skipped_no_transform\": " << run.skippedNoTransform()
      << ",\n  \"skipped_malformed\": " << run.skippedMalformed() << ",\n  \"bag_duration_s\": " << duration
      << ",\n  \"cpu_s\": " << cpu << ",\n  \"offline_real_time_factor\": " << (cpu > 0.0 ? duration / cpu : 0.0)
      << ",\n  \"nodes\": " << stats.num_nodes << ",\n  \"submaps\": " << stats.num_submaps
      << ",\n  \"constraints\": " << stats.num_constraints << ",\n  \"loop_closures\": " << stats.num_loop_closures
      << ",\n  \"grid_memory_mb\": " << stats.grid_memory_bytes / 1e6
      << ",\n  \"odometry_scale\": " << run.slam().odometryScale()
      << ",\n  \"columns\": [\"stamp\", \"x\", \"y\", \"yaw\", \"matched\", \"score\", \"localization\", \"cpu_ms\", "
         "\"grid_memory_mb\"],\n  \"poses\": [";
  for (size_t i = 0; i < outcomes.size(); ++i) {
    const ScanResult& r = outcomes[i].result;
    out << (i ? ",\n    " : "\n    ") << "[" << outcomes[i].stamp << ", " << r.pose.x << ", " << r.pose.y << ", "
        << r.pose.theta << ", " << (r.matched ? 1 : 0) << ", " << r.score << ", "
        << (r.mode == SlamMode::kLocalization ? 1 : 0) << ", " << outcomes[i].cpu_ms << ", "
        << outcomes[i].grid_memory_mb << "]";
  }
  out << "\n  ]\n}\n";
}

int runOffline(const OfflineSettings& settings, const SlamOptions& options, const FrameSettings& frames) {
  rosbag::Bag bag;
  try {
    bag.open(settings.bag, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    ROS_FATAL("slam_offline: cannot open the bag %s: %s", settings.bag.c_str(), e.what());
    return 2;
  }
  rosbag::View span(bag);
  tf2::BufferCore tf(span.getEndTime() - span.getBeginTime() + ros::Duration(60.0));
  loadTransforms(bag, &tf);
  OfflineRun run(options, frames);
  std::vector<CloudOutcome> outcomes;
  double cpu = 0.0, first = -1.0, last = 0.0;
  rosbag::View clouds(bag, rosbag::TopicQuery(bothSpellings(settings.cloud_topic)));
  for (const rosbag::MessageInstance& m : clouds) {
    const auto cloud = m.instantiate<sensor_msgs::PointCloud2>();
    if (!cloud) continue;
    if (settings.end_time > 0.0 && cloud->header.stamp.toSec() > settings.end_time) break;
    CloudOutcome outcome;
    if (!run.add(*cloud, tf, &outcome, &cpu)) continue;
    if (first < 0.0) first = outcome.stamp;
    last = outcome.stamp;
    outcomes.push_back(outcome);
  }
  if (outcomes.empty()) {
    ROS_FATAL("slam_offline: no usable cloud on %s in %s (%d without a transform, %d malformed)",
              settings.cloud_topic.c_str(), settings.bag.c_str(), run.skippedNoTransform(), run.skippedMalformed());
    return 2;
  }
  writeJson(settings.output, outcomes, run, cpu, first, last);
  if (!settings.map_output.empty()) {
    std::string error;
    if (!saveMap(run.slam().buildMap(), settings.map_output, &error)) {
      ROS_FATAL("slam_offline: cannot save the map to %s: %s", settings.map_output.c_str(), error.c_str());
      return 2;
    }
  }
  ROS_INFO("slam_offline: %zu clouds over %.1f s of bag in %.2f s of CPU (%.1fx real time) -> %s", outcomes.size(),
           last - first, cpu, cpu > 0 ? (last - first) / cpu : 0.0, settings.output.c_str());
  return 0;
}

}  // namespace
}  // namespace carolo_slam

int main(int argc, char** argv) {
  ros::init(argc, argv, "slam_offline", ros::init_options::AnonymousName);
  ros::NodeHandle pnh("~");
  carolo_slam::OfflineSettings settings;
  carolo_slam::SlamOptions options;
  carolo_slam::FrameSettings frames;
  try {
    options = carolo_slam::readOptions(pnh);
    frames = carolo_slam::readFrameSettings(pnh);
    settings.bag = carolo_params::read<std::string>(pnh, "bag", "");
    settings.output = carolo_params::read<std::string>(pnh, "output", "");
    settings.cloud_topic = carolo_params::read<std::string>(pnh, "cloud_topic", "/RoadPointCloud2");
    settings.map_output = carolo_params::read<std::string>(pnh, "map_output", "");
    settings.end_time = carolo_params::readInRange(pnh, "end_time", 0.0, 0.0, 1e9);
    if (settings.bag.empty() || settings.output.empty()) {
      throw carolo_params::ParameterError("parameters '" + pnh.resolveName("bag") + "' and '" +
                                          pnh.resolveName("output") + "' must name the input bag and the output JSON");
    }
  } catch (const carolo_params::ParameterError& error) {
    ROS_FATAL("slam_offline: %s", error.what());
    return 2;
  }
  return carolo_slam::runOffline(settings, options, frames);
}
