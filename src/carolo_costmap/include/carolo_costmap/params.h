#ifndef CAROLO_COSTMAP_PARAMS_H_
#define CAROLO_COSTMAP_PARAMS_H_

#include <ros/node_handle.h>

#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace carolo_costmap {
/** A parameter with a value that cannot be used; the message names the parameter's full name. */
class ParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** Reads nh/name (default if unset); a set value of the wrong type is an error, not a silent default. */
template <typename T>
T readParam(const ros::NodeHandle& nh, const std::string& name, const T& default_value) {
  if (!nh.hasParam(name)) return default_value;
  T value;
  if (!nh.getParam(name, value)) throw ParameterError("parameter '" + nh.resolveName(name) + "' has the wrong type");
  return value;
}

/** Throws ParameterError naming full_name unless min_value <= value <= max_value (NaN never passes). */
template <typename T>
void checkParamRange(const std::string& full_name, const T& value, const T& min_value, const T& max_value) {
  if (!(value >= min_value) || !(value <= max_value)) {
    std::ostringstream msg;
    msg << "parameter '" << full_name << "' = " << value << " is outside [" << min_value << ", " << max_value << "]";
    throw ParameterError(msg.str());
  }
}

/** readParam for numbers, checked to lie in [min_value, max_value] (and to be finite for doubles). */
template <typename T>
T readParamInRange(const ros::NodeHandle& nh, const std::string& name, const T& default_value, const T& min_value,
                   const T& max_value = std::numeric_limits<T>::max()) {
  T value;
  if (!nh.hasParam(name)) {
    value = default_value;
  } else if (!nh.getParam(name, value)) {
    // An int given where a double is expected (e.g. "width: 9") is fine for doubles.
    int as_int;
    if (std::is_floating_point<T>::value && nh.getParam(name, as_int))
      value = static_cast<T>(as_int);
    else
      throw ParameterError("parameter '" + nh.resolveName(name) + "' has the wrong type");
  }
  checkParamRange(nh.resolveName(name), value, min_value, max_value);
  return value;
}
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_PARAMS_H_
