#include <carolo_costmap/footprint_params.h>
#include <carolo_params/params.h>
#include <ros/console.h>

#include <sstream>

namespace carolo_costmap {
namespace {
double numberOf(XmlRpc::XmlRpcValue& value, const std::string& full_param_name, int index, const char* coordinate) {
  if (value.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<int>(value);
  if (value.getType() == XmlRpc::XmlRpcValue::TypeDouble) return static_cast<double>(value);
  std::ostringstream msg;
  msg << "parameter '" << full_param_name << "': point " << index << ": " << coordinate << " is not a number";
  throw FootprintError(msg.str());
}
}  // namespace

std::vector<geometry_msgs::Point> makeFootprintFromXMLRPC(XmlRpc::XmlRpcValue& footprint_xmlrpc,
                                                          const std::string& full_param_name) {
  if (footprint_xmlrpc.getType() == XmlRpc::XmlRpcValue::TypeString)
    return parseFootprintString(static_cast<std::string>(footprint_xmlrpc), full_param_name);
  if (footprint_xmlrpc.getType() != XmlRpc::XmlRpcValue::TypeArray)
    throw FootprintError("parameter '" + full_param_name +
                         "' must be a list of [x, y] points or a string \"[[x1, y1], [x2, y2], ...]\"");
  std::vector<geometry_msgs::Point> footprint;
  for (int i = 0; i < footprint_xmlrpc.size(); ++i) {
    XmlRpc::XmlRpcValue& point = footprint_xmlrpc[i];
    if (point.getType() != XmlRpc::XmlRpcValue::TypeArray || point.size() != 2) {
      std::ostringstream msg;
      msg << "parameter '" << full_param_name << "': point " << i << " is not a pair [x, y]";
      throw FootprintError(msg.str());
    }
    geometry_msgs::Point p;
    p.x = numberOf(point[0], full_param_name, i, "x");
    p.y = numberOf(point[1], full_param_name, i, "y");
    p.z = 0.0;
    footprint.push_back(p);
  }
  validateFootprint(footprint, full_param_name);
  return footprint;
}

FootprintFromParams readFootprintParams(const ros::NodeHandle& nh) {
  FootprintFromParams result;
  // searchParam looks in nh's namespace and then in its parents (costmap_2d's lookup), so that one
  // move_base/footprint serves the local and the global costmap.
  std::string footprint_name;
  if (nh.searchParam("footprint", footprint_name)) {
    XmlRpc::XmlRpcValue value;
    nh.getParam(footprint_name, value);
    const bool means_radius = value.getType() == XmlRpc::XmlRpcValue::TypeString &&
                              (static_cast<std::string>(value).empty() || static_cast<std::string>(value) == "[]");
    if (!means_radius) {
      result.points = makeFootprintFromXMLRPC(value, footprint_name);
      result.parameter = footprint_name;
      return result;
    }
  }
  std::string radius_name;
  if (nh.searchParam("robot_radius", radius_name)) {
    const double radius = carolo_params::readInRange(nh, radius_name, kDefaultRobotRadius, 0.0, 100.0);
    result.points = makeFootprintFromRadius(radius);
    result.parameter = radius_name;
    return result;
  }
  std::ostringstream warning;
  warning << "no footprint and no robot_radius in '" << nh.getNamespace()
          << "' or its parents (parameters 'footprint', 'robot_radius'); using the default robot_radius "
          << kDefaultRobotRadius << " m";
  result.warning = warning.str();
  result.points = makeFootprintFromRadius(kDefaultRobotRadius);
  return result;
}

std::vector<geometry_msgs::Point> makeFootprintFromParams(const ros::NodeHandle& nh) {
  FootprintFromParams footprint = readFootprintParams(nh);
  if (!footprint.warning.empty()) ROS_WARN("%s", footprint.warning.c_str());
  return footprint.points;
}
}  // namespace carolo_costmap
