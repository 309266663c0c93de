#include <carolo_costmap/costmap_2d_ros.h>
#include <carolo_costmap/footprint.h>
#include <carolo_costmap/footprint_params.h>

#include <carolo_params/params.h>
#include <geometry_msgs/PolygonStamped.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

namespace carolo_costmap {
namespace {
using carolo_params::ParameterError;

std::string xmlString(XmlRpc::XmlRpcValue& entry, const char* key, const std::string& param, int index) {
  if (entry.getType() != XmlRpc::XmlRpcValue::TypeStruct || !entry.hasMember(key) ||
      entry[key].getType() != XmlRpc::XmlRpcValue::TypeString) {
    throw ParameterError("parameter '" + param + "': entry " + std::to_string(index) + " needs a string '" + key +
                         "' (entries are {name: ..., type: ...})");
  }
  return static_cast<std::string>(entry[key]);
}

// costmap_2d's copyParentParameters: what a costmap sets for its standard layers (the older YAML
// style) is copied into the layer's namespace before the layer starts, replacing the layer's own.
void copyParentParameters(const ros::NodeHandle& costmap_nh, const std::string& layer_name, const std::string& type) {
  static const std::map<std::string, std::vector<std::string> > kCopied = {
      {"carolo_costmap::ObstacleLayer",
       {"max_obstacle_height", "raytrace_range", "obstacle_range", "track_unknown_space"}},
      {"carolo_costmap::InflationLayer", {"cost_scaling_factor", "inflation_radius"}}};
  const auto names = kCopied.find(type);
  if (names == kCopied.end()) return;
  const ros::NodeHandle layer_nh(costmap_nh, layer_name);
  for (const std::string& name : names->second) {
    XmlRpc::XmlRpcValue value;
    if (costmap_nh.getParam(name, value)) layer_nh.setParam(name, value);
  }
}
}  // namespace

Costmap2DROS::Costmap2DROS(const std::string& name, tf2_ros::Buffer& tf)
    : name_(name),
      tf_(tf),
      plugin_loader_("carolo_costmap", "carolo_costmap::Layer"),
      private_nh_("~/" + name),
      stop_updates_(false),
      stopped_(false),
      shutdown_(false),
      have_pose_(false) {
  const ros::NodeHandle& nh = private_nh_;
  global_frame_ = carolo_params::read<std::string>(nh, "global_frame", "map");
  robot_base_frame_ = carolo_params::read<std::string>(nh, "robot_base_frame", "base_link");
  transform_tolerance_ = carolo_params::readInRange(nh, "transform_tolerance", 0.3, 0.0, 60.0);
  update_frequency_ = carolo_params::readInRange(nh, "update_frequency", 5.0, 1e-3, 1000.0);
  publish_frequency_ = carolo_params::readInRange(nh, "publish_frequency", 0.0, 0.0, 1000.0);
  const bool rolling_window = carolo_params::read(nh, "rolling_window", false);
  const bool track_unknown_space = carolo_params::read(nh, "track_unknown_space", false);
  const bool always_send_full_costmap = carolo_params::read(nh, "always_send_full_costmap", false);
  const double resolution = carolo_params::readInRange(nh, "resolution", 0.05, 1e-4, 100.0);
  const double width = carolo_params::readInRange(nh, "width", 10.0, resolution, 1e5);
  const double height = carolo_params::readInRange(nh, "height", 10.0, resolution, 1e5);
  const double origin_x = carolo_params::readInRange(nh, "origin_x", 0.0, -1e6, 1e6);
  const double origin_y = carolo_params::readInRange(nh, "origin_y", 0.0, -1e6, 1e6);
  footprint_padding_ = carolo_params::readInRange(nh, "footprint_padding", 0.01, -10.0, 10.0);
  if (global_frame_.empty()) throw ParameterError("parameter '" + nh.resolveName("global_frame") + "' is empty");
  if (robot_base_frame_.empty())
    throw ParameterError("parameter '" + nh.resolveName("robot_base_frame") + "' is empty");

  layered_costmap_.reset(new LayeredCostmap(global_frame_, rolling_window, track_unknown_space));
  // Rounded, not truncated: 0.3 m / 0.05 m is 5.999... in floating point and must give 6 cells.
  const auto cells_x = static_cast<unsigned int>(std::lround(width / resolution));
  const auto cells_y = static_cast<unsigned int>(std::lround(height / resolution));
  layered_costmap_->resizeMap(cells_x, cells_y, resolution, origin_x, origin_y);

  const FootprintFromParams footprint = readFootprintParams(nh);
  if (footprint.warning.empty())
    ROS_INFO("%s: footprint from '%s'", name_.c_str(), footprint.parameter.c_str());
  else
    ROS_WARN("%s: %s", name_.c_str(), footprint.warning.c_str());
  setUnpaddedRobotFootprint(footprint.points);
  loadPlugins(nh);
  // Layers sized and told the footprint after they all exist, as costmap_2d does.
  layered_costmap_->resizeMap(cells_x, cells_y, resolution, origin_x, origin_y);
  layered_costmap_->setFootprint(padded_footprint_);
  loadSensorRates();

  publisher_.reset(new Costmap2DPublisher(&private_nh_, layered_costmap_->getCostmap(), global_frame_, "costmap",
                                          always_send_full_costmap));
  footprint_pub_ = private_nh_.advertise<geometry_msgs::PolygonStamped>("footprint", 1);
  clear_service_ = private_nh_.advertiseService("clear_costmaps", &Costmap2DROS::clearCostmapsService, this);

  map_update_thread_ = std::thread(&Costmap2DROS::mapUpdateLoop, this);
}

Costmap2DROS::~Costmap2DROS() {
  shutdown_ = true;
  if (map_update_thread_.joinable()) map_update_thread_.join();
  publisher_.reset();
  // Plugins come from the class loader's libraries: destroy them before the loader unloads those.
  layered_costmap_.reset();
}

void Costmap2DROS::loadPlugins(const ros::NodeHandle& nh) {
  XmlRpc::XmlRpcValue plugins;
  if (!nh.getParam("plugins", plugins)) {
    ROS_INFO("%s: no 'plugins' parameter, using obstacle_layer + inflation_layer", name_.c_str());
    plugins = XmlRpc::XmlRpcValue();
    plugins.setSize(2);
    plugins[0]["name"] = "obstacle_layer";
    plugins[0]["type"] = "carolo_costmap::ObstacleLayer";
    plugins[1]["name"] = "inflation_layer";
    plugins[1]["type"] = "carolo_costmap::InflationLayer";
  }
  const std::string param = nh.resolveName("plugins");
  if (plugins.getType() != XmlRpc::XmlRpcValue::TypeArray)
    throw ParameterError("parameter '" + param + "' must be a list of {name: ..., type: ...}");
  for (int i = 0; i < plugins.size(); ++i) {
    const std::string plugin_name = xmlString(plugins[i], "name", param, i);
    const std::string type = xmlString(plugins[i], "type", param, i);
    ROS_INFO("%s: using plugin \"%s\" (%s)", name_.c_str(), plugin_name.c_str(), type.c_str());
    copyParentParameters(nh, plugin_name, type);
    boost::shared_ptr<Layer> plugin = plugin_loader_.createInstance(type);
    layered_costmap_->addPlugin(plugin);
    plugin->initialize(layered_costmap_.get(), name_ + "/" + plugin_name, &tf_);
  }
}

void Costmap2DROS::setUnpaddedRobotFootprint(const std::vector<geometry_msgs::Point>& points) {
  unpadded_footprint_ = points;
  padded_footprint_ = points;
  padFootprint(padded_footprint_, footprint_padding_);
  if (layered_costmap_) layered_costmap_->setFootprint(padded_footprint_);
}

void Costmap2DROS::setUnpaddedRobotFootprintPolygon(const geometry_msgs::Polygon& footprint) {
  setUnpaddedRobotFootprint(toPointVector(footprint));
}

geometry_msgs::Polygon Costmap2DROS::getRobotFootprintPolygon() const {
  return toPolygon(padded_footprint_);
}

void Costmap2DROS::getOrientedFootprint(std::vector<geometry_msgs::Point>& oriented_footprint) const {
  geometry_msgs::PoseStamped pose;
  {
    std::lock_guard<std::mutex> lock(pose_mutex_);
    pose = last_pose_;
  }
  transformFootprint(pose.pose.position.x, pose.pose.position.y, tf2::getYaw(pose.pose.orientation), padded_footprint_,
                     oriented_footprint);
}

bool Costmap2DROS::getRobotPose(geometry_msgs::PoseStamped& global_pose) const {
  geometry_msgs::TransformStamped transform;
  try {
    transform = tf_.lookupTransform(global_frame_, robot_base_frame_, ros::Time(0));
  } catch (const tf2::TransformException& ex) {
    ROS_WARN_THROTTLE(5.0, "%s: no robot pose (%s -> %s): %s", name_.c_str(), global_frame_.c_str(),
                      robot_base_frame_.c_str(), ex.what());
    return false;
  }
  // A chain of static transforms has stamp 0 and never gets old.
  const ros::Time now = ros::Time::now();
  if (!transform.header.stamp.isZero() && (now - transform.header.stamp).toSec() > transform_tolerance_) {
    ROS_WARN_THROTTLE(5.0, "%s: robot pose (%s -> %s) is %.3f s old, more than transform_tolerance %.3f s",
                      name_.c_str(), global_frame_.c_str(), robot_base_frame_.c_str(),
                      (now - transform.header.stamp).toSec(), transform_tolerance_);
    return false;
  }
  global_pose.header = transform.header;
  global_pose.header.frame_id = global_frame_;
  global_pose.pose.position.x = transform.transform.translation.x;
  global_pose.pose.position.y = transform.transform.translation.y;
  global_pose.pose.position.z = transform.transform.translation.z;
  global_pose.pose.orientation = transform.transform.rotation;
  return true;
}

bool Costmap2DROS::updateMap() {
  if (stop_updates_) return false;
  geometry_msgs::PoseStamped pose;
  if (!getRobotPose(pose)) return false;
  const double yaw = tf2::getYaw(pose.pose.orientation);
  layered_costmap_->updateMap(pose.pose.position.x, pose.pose.position.y, yaw);
  {
    std::lock_guard<std::mutex> lock(pose_mutex_);
    last_pose_ = pose;
    have_pose_ = true;
  }
  unsigned int x0, xn, y0, yn;
  layered_costmap_->getBounds(&x0, &xn, &y0, &yn);
  std::lock_guard<Costmap2D::mutex_t> lock(*getCostmap()->getMutex());
  publisher_->updateBounds(x0, xn, y0, yn);
  return true;
}

void Costmap2DROS::publishFootprint() {
  geometry_msgs::PolygonStamped footprint;
  {
    std::lock_guard<std::mutex> lock(pose_mutex_);
    if (!have_pose_) return;
    footprint.header.stamp = last_pose_.header.stamp;
  }
  footprint.header.frame_id = global_frame_;
  std::vector<geometry_msgs::Point> oriented;
  getOrientedFootprint(oriented);
  footprint.polygon = toPolygon(oriented);
  footprint_pub_.publish(footprint);
}

void Costmap2DROS::mapUpdateLoop() {
  // Paced on ROS time (simulated time when use_sim_time, so the rates hold however fast the simulator
  // runs), polled with short wall-clock sleeps so that a paused clock never blocks shutdown.
  const ros::Duration period(1.0 / update_frequency_);
  const ros::Duration publish_period(publish_frequency_ > 0.0 ? 1.0 / publish_frequency_ : 0.0);
  auto wait_until = [this, &period](const ros::Time& t) {
    while (!shutdown_ && ros::ok()) {
      const ros::Time now = ros::Time::now();
      // A clock that jumped back (simulation restarted) would otherwise stall the loop.
      if ((now >= t && !now.isZero()) || t - now > period * 2.0) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  };
  while (!shutdown_ && ros::ok() && ros::Time::now().isZero())
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ros::Time next_cycle = ros::Time::now();
  ros::Time next_publish = next_cycle;
  while (!shutdown_ && ros::ok()) {
    const auto wall_start = std::chrono::steady_clock::now();
    if (!stopped_ && updateMap()) warnIfNotCurrent();
    const ros::Time now = ros::Time::now();
    if (next_publish - now > publish_period * 2.0) next_publish = now;  // the clock jumped back
    if (publish_frequency_ > 0.0 && now >= next_publish && isInitialized()) {
      {
        std::lock_guard<Costmap2D::mutex_t> lock(*getCostmap()->getMutex());
        publisher_->publishCostmap();
      }
      publishFootprint();
      next_publish = now + publish_period;
    }
    next_cycle += period;
    const ros::Time end = ros::Time::now();
    if (end > next_cycle) {
      ROS_WARN_THROTTLE(10.0, "%s: map update loop missed its desired rate of %.1f Hz (cycle took %.4f s wall time)",
                        name_.c_str(), update_frequency_,
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
      next_cycle = end;
      continue;
    }
    if (next_cycle - end > period * 2.0) next_cycle = end + period;  // the clock jumped back
    wait_until(next_cycle);
  }
}

void Costmap2DROS::loadSensorRates() {
  for (const auto& plugin : *layered_costmap_->getPlugins()) {
    const ros::NodeHandle layer_nh("~/" + plugin->getName());
    const std::string sources = carolo_params::read<std::string>(layer_nh, "observation_sources", "");
    std::istringstream names(sources);
    std::string source;
    while (names >> source) {
      const ros::NodeHandle source_nh(layer_nh, source);
      // The layer has checked these values already (a bad one stopped it).
      const std::string topic = carolo_params::read<std::string>(source_nh, "topic", source);
      const double rate = carolo_params::read(source_nh, "expected_update_rate", 0.0);
      if (rate > 0.0) sensor_rates_[plugin->getName()].push_back(SensorRate{topic, rate});
    }
  }
}

void Costmap2DROS::warnIfNotCurrent() {
  // Only the layers' own flags are read here (set by their updateBounds in this thread), so the
  // navigator's isCurrent() calls from its thread are unaffected.
  const ros::Time now = ros::Time::now();
  std::ostringstream stale;
  for (const auto& plugin : *layered_costmap_->getPlugins()) {
    const std::string& layer = plugin->getName();
    if (!plugin->isEnabled() || plugin->isCurrent()) {
      const auto it = stale_since_.find(layer);
      if (it != stale_since_.end()) {
        ROS_INFO("%s: layer %s is current again after %.2f s", name_.c_str(), layer.c_str(),
                 (now - it->second).toSec());
        stale_since_.erase(it);
      }
      continue;
    }
    const ros::Time since = stale_since_.emplace(layer, now).first->second;
    const auto rates = sensor_rates_.find(layer);
    if (rates == sensor_rates_.end()) {
      stale << " Layer " << layer << " is not current.";
      continue;
    }
    // The layer is stale when one of its rated sources is; which one is not visible from here, so
    // all are named (costmap_2d's message, with a lower bound on the age: stale since `since`).
    std::ostringstream topics, periods;
    for (size_t i = 0; i < rates->second.size(); ++i) {
      topics << (i ? " or " : "") << rates->second[i].topic;
      periods << (i ? " / " : "") << std::fixed << std::setprecision(2) << rates->second[i].expected_update_rate;
    }
    // one source: it was already a period old when the layer went stale
    const double before_stale = rates->second.size() == 1 ? rates->second[0].expected_update_rate : 0.0;
    stale << " The " << topics.str() << " observation buffer has not been updated for at least " << std::fixed
          << std::setprecision(2) << (now - since).toSec() + before_stale << " seconds, and it should be updated every "
          << periods.str() << " seconds (layer " << layer << ").";
  }
  if (stale.str().empty()) return;
  // Throttled per costmap (a ROS_WARN_THROTTLE call site would be shared by all costmaps of the node).
  if (last_stale_warning_.isZero() || now < last_stale_warning_ || (now - last_stale_warning_).toSec() >= 1.0) {
    ROS_WARN("%s:%s", name_.c_str(), stale.str().c_str());
    last_stale_warning_ = now;
  }
}

void Costmap2DROS::resetLayers() {
  std::lock_guard<Costmap2D::mutex_t> lock(*getCostmap()->getMutex());
  getCostmap()->resetMaps();
  for (auto& plugin : *layered_costmap_->getPlugins()) plugin->reset();
}

bool Costmap2DROS::clearCostmapsService(std_srvs::Empty::Request& /*req*/, std_srvs::Empty::Response& /*resp*/) {
  resetLayers();
  return true;
}

// start/stop do not take the costmap mutex: unsubscribing waits for running callbacks, and a layer's
// callback may itself wait for that mutex.
void Costmap2DROS::start() {
  if (stopped_) {
    for (auto& plugin : *layered_costmap_->getPlugins()) plugin->activate();
    stopped_ = false;
  }
  stop_updates_ = false;
}

void Costmap2DROS::stop() {
  stop_updates_ = true;
  for (auto& plugin : *layered_costmap_->getPlugins()) plugin->deactivate();
  stopped_ = true;
}

void Costmap2DROS::pause() {
  stop_updates_ = true;
}

void Costmap2DROS::resume() {
  stop_updates_ = false;
}
}  // namespace carolo_costmap
