#include <carolo_costmap/footprint.h>
#include <carolo_costmap/obstacle_grid.h>
#include <carolo_costmap/obstacle_layer.h>

#include <carolo_params/params.h>
#include <sensor_msgs/point_cloud_conversion.h>
#include <pluginlib/class_list_macros.hpp>

#include <boost/bind/bind.hpp>
#include <sstream>

PLUGINLIB_EXPORT_CLASS(carolo_costmap::ObstacleLayer, carolo_costmap::Layer)

namespace carolo_costmap {
namespace {
const char* failureReasonText(tf2_ros::FilterFailureReason reason) {
  switch (reason) {
    case tf2_ros::filter_failure_reasons::OutTheBack:
      return "its stamp is older than the transforms in the tf buffer";
    case tf2_ros::filter_failure_reasons::EmptyFrameID:
      return "its frame_id is empty";
    default:
      return "no transform arrived in time (queue full)";
  }
}

// costmap_2d looks the ranges up with searchParam: in the source's namespace, then the layer's, the
// costmap's and further up, so that one value can serve all sources.
double readSearchedRange(const ros::NodeHandle& source_node, const std::string& name, double default_value) {
  std::string full_name;
  if (!source_node.searchParam(name, full_name)) return default_value;
  return carolo_params::readInRange(source_node, full_name, default_value, 0.0);
}

// Appends the buffers' observations and then the static ones; false if a buffer is not current.
bool collectObservations(const std::vector<std::shared_ptr<ObservationBuffer> >& buffers,
                         const std::vector<Observation>& static_observations, std::vector<Observation>& observations) {
  bool current = true;
  for (const auto& buffer : buffers) {
    buffer->getObservations(observations);
    current = buffer->isCurrent() && current;
  }
  observations.insert(observations.end(), static_observations.begin(), static_observations.end());
  return current;
}

std::vector<std::string> splitSources(const std::string& sources) {
  std::istringstream ss(sources);
  std::vector<std::string> names;
  std::string name;
  while (ss >> name) names.push_back(name);
  return names;
}
}  // namespace

ObstacleLayer::~ObstacleLayer() {
  // Filters reference the subscribers; drop them first.
  observation_notifiers_.clear();
  observation_subscribers_.clear();
}

void ObstacleLayer::warnDropped(const std::string& topic, const std::string& what) const {
  ROS_WARN_THROTTLE(5.0, "%s: message on '%s' dropped: %s", name_.c_str(), topic.c_str(), what.c_str());
}

template <typename Message>
void ObstacleLayer::subscribeSource(ros::NodeHandle& g_nh, const std::string& topic,
                                    const std::function<void(const boost::shared_ptr<const Message>&)>& callback) {
  const uint32_t queue_size = 50;
  auto sub = std::make_shared<message_filters::Subscriber<Message> >(g_nh, topic, queue_size);
  auto filter = std::make_shared<tf2_ros::MessageFilter<Message> >(*sub, *tf_, global_frame_, queue_size, g_nh);
  filter->registerCallback(boost::function<void(const boost::shared_ptr<const Message>&)>(callback));
  filter->registerFailureCallback(
      [this, topic](const boost::shared_ptr<const Message>&, tf2_ros::FilterFailureReason reason) {
        warnDropped(topic, failureReasonText(reason));
      });
  observation_subscribers_.push_back(sub);
  observation_notifiers_.push_back(filter);
  resubscribers_.push_back([sub]() { sub->subscribe(); });
}

void ObstacleLayer::onInitialize() {
  ros::NodeHandle nh("~/" + name_);
  ros::NodeHandle g_nh;
  rolling_window_ = layered_costmap_->isRolling();
  global_frame_ = layered_costmap_->getGlobalFrameID();

  enabled_ = carolo_params::read(nh, "enabled", true);
  footprint_clearing_enabled_ = carolo_params::read(nh, "footprint_clearing_enabled", true);
  max_obstacle_height_ = carolo_params::readInRange(nh, "max_obstacle_height", 2.0, -1e9);
  combination_method_ = carolo_params::readInRange(nh, "combination_method", 1, 0, 1);
  const bool track_unknown_space =
      carolo_params::read(nh, "track_unknown_space", layered_costmap_->isTrackingUnknown());
  default_value_ = track_unknown_space ? NO_INFORMATION : FREE_SPACE;
  const double transform_tolerance = carolo_params::readInRange(nh, "transform_tolerance", 0.2, 0.0);
  const std::string sources = carolo_params::read<std::string>(nh, "observation_sources", "");

  CostmapLayer::matchSize();
  current_ = true;

  for (const std::string& source : splitSources(sources)) {
    ros::NodeHandle source_node(nh, source);
    const std::string topic = carolo_params::read<std::string>(source_node, "topic", source);
    const std::string sensor_frame = carolo_params::read<std::string>(source_node, "sensor_frame", "");
    const double observation_keep_time = carolo_params::readInRange(source_node, "observation_persistence", 0.0, 0.0);
    const double expected_update_rate = carolo_params::readInRange(source_node, "expected_update_rate", 0.0, 0.0);
    const std::string data_type = carolo_params::read<std::string>(source_node, "data_type", "PointCloud");
    const double min_obstacle_height = carolo_params::read(source_node, "min_obstacle_height", 0.0);
    const double max_obstacle_height = carolo_params::read(source_node, "max_obstacle_height", 2.0);
    const bool inf_is_valid = carolo_params::read(source_node, "inf_is_valid", false);
    const bool clearing = carolo_params::read(source_node, "clearing", false);
    const bool marking = carolo_params::read(source_node, "marking", true);
    const double obstacle_range = readSearchedRange(source_node, "obstacle_range", 2.5);
    const double raytrace_range = readSearchedRange(source_node, "raytrace_range", 3.0);

    if (!(min_obstacle_height <= max_obstacle_height))
      throw carolo_params::ParameterError("parameters '" + source_node.resolveName("min_obstacle_height") +
                                          "' must not exceed '" + source_node.resolveName("max_obstacle_height") + "'");
    if (data_type != "LaserScan" && data_type != "PointCloud2" && data_type != "PointCloud")
      throw carolo_params::ParameterError("parameter '" + source_node.resolveName("data_type") + "' = '" + data_type +
                                          "' is not one of LaserScan, PointCloud2, PointCloud");
    if (inf_is_valid && data_type != "LaserScan")
      ROS_WARN("%s: inf_is_valid only applies to LaserScan sources; ignored for '%s'", name_.c_str(), source.c_str());

    auto buffer = std::make_shared<ObservationBuffer>(
        topic, observation_keep_time, expected_update_rate, min_obstacle_height, max_obstacle_height, obstacle_range,
        raytrace_range, *tf_, global_frame_, sensor_frame, transform_tolerance);
    observation_buffers_.push_back(buffer);
    if (marking) marking_buffers_.push_back(buffer);
    if (clearing) clearing_buffers_.push_back(buffer);

    ROS_DEBUG("%s: source %s on %s (%s), marking %d clearing %d", name_.c_str(), source.c_str(), topic.c_str(),
              data_type.c_str(), marking, clearing);

    if (data_type == "LaserScan") {
      const bool valid_inf = inf_is_valid;
      subscribeSource<sensor_msgs::LaserScan>(g_nh, topic,
                                              [this, buffer, valid_inf](const sensor_msgs::LaserScanConstPtr& m) {
                                                if (valid_inf)
                                                  laserScanValidInfCallback(m, buffer);
                                                else
                                                  laserScanCallback(m, buffer);
                                              });
    } else if (data_type == "PointCloud2") {
      subscribeSource<sensor_msgs::PointCloud2>(
          g_nh, topic, [this, buffer](const sensor_msgs::PointCloud2ConstPtr& m) { pointCloud2Callback(m, buffer); });
    } else {
      subscribeSource<sensor_msgs::PointCloud>(
          g_nh, topic, [this, buffer](const sensor_msgs::PointCloudConstPtr& m) { pointCloudCallback(m, buffer); });
    }
    if (!sensor_frame.empty()) observation_notifiers_.back()->setTargetFrames({global_frame_, sensor_frame});
  }
}

void ObstacleLayer::bufferObservation(const std::shared_ptr<ObservationBuffer>& buffer, const char* kind,
                                      const std::function<std::string()>& add) {
  try {
    const std::string dropped = add();
    if (!dropped.empty())
      ROS_WARN_THROTTLE(5.0, "%s: %s on '%s': %s", name_.c_str(), kind, buffer->topicName().c_str(), dropped.c_str());
  } catch (const ObservationError& e) {
    warnDropped(buffer->topicName(), e.what());
  }
}

void ObstacleLayer::laserScanCallback(const sensor_msgs::LaserScanConstPtr& message,
                                      const std::shared_ptr<ObservationBuffer>& buffer) {
  bufferObservation(buffer, "scan", [&]() { return buffer->bufferScan(*message, false); });
}

void ObstacleLayer::laserScanValidInfCallback(const sensor_msgs::LaserScanConstPtr& message,
                                              const std::shared_ptr<ObservationBuffer>& buffer) {
  bufferObservation(buffer, "scan", [&]() { return buffer->bufferScan(*message, true); });
}

void ObstacleLayer::pointCloud2Callback(const sensor_msgs::PointCloud2ConstPtr& message,
                                        const std::shared_ptr<ObservationBuffer>& buffer) {
  bufferObservation(buffer, "cloud", [&]() { return buffer->bufferCloud(*message); });
}

void ObstacleLayer::pointCloudCallback(const sensor_msgs::PointCloudConstPtr& message,
                                       const std::shared_ptr<ObservationBuffer>& buffer) {
  sensor_msgs::PointCloud2 cloud2;
  if (!sensor_msgs::convertPointCloudToPointCloud2(*message, cloud2)) {
    warnDropped(buffer->topicName(), "cannot convert the PointCloud to a PointCloud2");
    return;
  }
  pointCloud2Callback(boost::make_shared<const sensor_msgs::PointCloud2>(cloud2), buffer);
}

bool ObstacleLayer::getMarkingObservations(std::vector<Observation>& marking_observations) const {
  return collectObservations(marking_buffers_, static_marking_observations_, marking_observations);
}

bool ObstacleLayer::getClearingObservations(std::vector<Observation>& clearing_observations) const {
  return collectObservations(clearing_buffers_, static_clearing_observations_, clearing_observations);
}

void ObstacleLayer::updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y,
                                 double* max_x, double* max_y) {
  if (rolling_window_) updateOrigin(robot_x - getSizeInMetersX() / 2, robot_y - getSizeInMetersY() / 2);
  if (!enabled_) return;
  useExtraBounds(min_x, min_y, max_x, max_y);

  std::vector<Observation> marking_observations, clearing_observations;
  bool current = getMarkingObservations(marking_observations);
  current = getClearingObservations(clearing_observations) && current;
  current_ = current;

  const WorldBounds bounds{min_x, min_y, max_x, max_y};
  // Clear first, then mark, so that one sensor's rays never erase another's (or its own) hits.
  for (const auto& obs : clearing_observations) {
    if (!raytraceFreespace(*this, obs, bounds))
      ROS_WARN_THROTTLE(5.0, "%s: sensor origin (%.2f, %.2f) is outside the costmap; not clearing", name_.c_str(),
                        obs.origin.x, obs.origin.y);
  }
  for (const auto& obs : marking_observations) markObservation(*this, obs, max_obstacle_height_, bounds);

  updateFootprint(robot_x, robot_y, robot_yaw, min_x, min_y, max_x, max_y);
}

void ObstacleLayer::updateFootprint(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y,
                                    double* max_x, double* max_y) {
  if (!footprint_clearing_enabled_) return;
  transformFootprint(robot_x, robot_y, robot_yaw, getFootprint(), transformed_footprint_);
  for (const auto& p : transformed_footprint_) touch(p.x, p.y, min_x, min_y, max_x, max_y);
}

void ObstacleLayer::updateCosts(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) {
  if (!enabled_) return;
  if (footprint_clearing_enabled_ && !transformed_footprint_.empty())
    setConvexPolygonCost(transformed_footprint_, FREE_SPACE);
  if (combination_method_ == 0)
    updateWithOverwrite(master_grid, min_i, min_j, max_i, max_j);
  else
    updateWithMax(master_grid, min_i, min_j, max_i, max_j);
}

void ObstacleLayer::addStaticObservation(const Observation& obs, bool marking, bool clearing) {
  if (marking) static_marking_observations_.push_back(obs);
  if (clearing) static_clearing_observations_.push_back(obs);
}

void ObstacleLayer::clearStaticObservations(bool marking, bool clearing) {
  if (marking) static_marking_observations_.clear();
  if (clearing) static_clearing_observations_.clear();
}

void ObstacleLayer::activate() {
  for (auto& resubscribe : resubscribers_) resubscribe();
  for (auto& buffer : observation_buffers_) buffer->resetLastUpdated();
}

void ObstacleLayer::deactivate() {
  for (auto& sub : observation_subscribers_) sub->unsubscribe();
}

void ObstacleLayer::reset() {
  // No unsubscribe/resubscribe as costmap_2d does: the caller holds the costmap mutex, and
  // unsubscribing waits for running callbacks. The buffered observations are applied again next cycle.
  resetMaps();
  for (auto& buffer : observation_buffers_) buffer->resetLastUpdated();
  current_ = true;
}
}  // namespace carolo_costmap
