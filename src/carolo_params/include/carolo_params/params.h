#ifndef CAROLO_PARAMS_PARAMS_H_
#define CAROLO_PARAMS_PARAMS_H_

// The workspace's one parameter policy for C++ (docs/DEVELOPING.md, "Parameters"):
// an unset parameter takes its documented default; a set value of the wrong type or outside its
// range is an error that names the parameter, the value and the allowed range. Nothing falls back
// to a default after an error: the node or plugin stops at start-up.

#include <ros/console.h>
#include <ros/node_handle.h>
#include <ros/this_node.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include "carolo_params/check.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace carolo_params {

/** Reads nh/name (default_value if unset); a set value of the wrong type is an error, not a default. */
template <typename T>
T read(const ros::NodeHandle& nh, const std::string& name, const T& default_value) {
  if (!nh.hasParam(name)) return default_value;
  T value;
  if (nh.getParam(name, value)) return value;
  // An int where a double is expected ("width: 9") is a double.
  if constexpr (std::is_floating_point<T>::value) {
    int as_int;
    if (nh.getParam(name, as_int)) return static_cast<T>(as_int);
  }
  XmlRpc::XmlRpcValue given;
  nh.getParam(name, given);
  std::ostringstream msg;
  msg << "parameter '" << nh.resolveName(name) << "' has the wrong type (got " << given << ")";
  throw ParameterError(msg.str());
}

/** read() for numbers, checked to lie in [min_value, max_value]. */
template <typename T>
T readInRange(const ros::NodeHandle& nh, const std::string& name, const T& default_value, const T& min_value,
              const T& max_value = std::numeric_limits<T>::max()) {
  const T value = read(nh, name, default_value);
  checkRange(nh.resolveName(name), value, min_value, max_value);
  return value;
}

/** A node's start-up exit on a bad parameter (the same as Python's carolo_params.ros.exit_on_error):
 *  a fatal message naming the node and the error, and the exit status 2 for main() to return. */
inline int startupFailure(const std::exception& error) {
  ROS_FATAL_STREAM(ros::this_node::getName() << ": " << error.what() << "; not starting");
  return 2;
}

}  // namespace carolo_params

#endif  // CAROLO_PARAMS_PARAMS_H_
