#ifndef CAROLO_COSTMAP_FOOTPRINT_PARAMS_H_
#define CAROLO_COSTMAP_FOOTPRINT_PARAMS_H_

#include <geometry_msgs/Point.h>
#include <ros/node_handle.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <string>
#include <vector>

#include <carolo_costmap/footprint.h>

namespace carolo_costmap {
/**
 * A footprint from a parameter value: a list of [x, y] pairs (ints or doubles) or a string in the
 * same notation. Throws FootprintError naming full_param_name, the offending point and the defect.
 */
std::vector<geometry_msgs::Point> makeFootprintFromXMLRPC(XmlRpc::XmlRpcValue& footprint_xmlrpc,
                                                          const std::string& full_param_name);

/** costmap_2d's robot_radius default, used when neither footprint nor robot_radius is set anywhere. */
constexpr double kDefaultRobotRadius = 0.46;

/** The unpadded footprint read from the parameters, and where it came from. */
struct FootprintFromParams {
  std::vector<geometry_msgs::Point> points;
  std::string parameter;  // full name of the parameter used; empty when the default radius is used
  std::string warning;    // set when neither parameter was found: names both and the default used
};

/**
 * The unpadded footprint as costmap_2d finds it: "footprint" looked up with searchParam (nh's
 * namespace, then its parents), a list of [x, y] or a string; "" or "[]" mean use the radius. Else
 * "robot_radius", looked up the same way (0..100 m), as a 16-gon. Else kDefaultRobotRadius with a
 * warning. Throws FootprintError or carolo_params::ParameterError naming the parameter found.
 */
FootprintFromParams readFootprintParams(const ros::NodeHandle& nh);

/** readFootprintParams' points; its warning, if any, is logged with ROS_WARN. */
std::vector<geometry_msgs::Point> makeFootprintFromParams(const ros::NodeHandle& nh);
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_FOOTPRINT_PARAMS_H_
