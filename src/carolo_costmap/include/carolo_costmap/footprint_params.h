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

/**
 * The unpadded footprint from nh's "footprint" (list or string; an empty list or "[]" means use
 * the radius) or else "robot_radius" (default 0.46, as costmap_2d). Throws FootprintError or ParameterError.
 */
std::vector<geometry_msgs::Point> makeFootprintFromParams(const ros::NodeHandle& nh);
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_FOOTPRINT_PARAMS_H_
