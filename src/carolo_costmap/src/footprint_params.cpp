#include <carolo_costmap/footprint_params.h>
#include <carolo_costmap/params.h>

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

std::vector<geometry_msgs::Point> makeFootprintFromParams(const ros::NodeHandle& nh) {
  if (nh.hasParam("footprint")) {
    XmlRpc::XmlRpcValue value;
    nh.getParam("footprint", value);
    const bool empty_list = value.getType() == XmlRpc::XmlRpcValue::TypeArray && value.size() == 0;
    const bool empty_string = value.getType() == XmlRpc::XmlRpcValue::TypeString &&
                              (static_cast<std::string>(value).empty() || static_cast<std::string>(value) == "[]");
    if (!empty_list && !empty_string) return makeFootprintFromXMLRPC(value, nh.resolveName("footprint"));
  }
  const double radius = readParamInRange(nh, "robot_radius", 0.46, 0.0, 100.0);
  return makeFootprintFromRadius(radius);
}
}  // namespace carolo_costmap
