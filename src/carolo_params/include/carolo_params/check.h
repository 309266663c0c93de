#ifndef CAROLO_PARAMS_CHECK_H_
#define CAROLO_PARAMS_CHECK_H_

// The ROS-free half of the parameter policy (params.h adds the parameter-server reads): the error
// type and the range check, for cores that validate a configuration without knowing ROS.

#include <sstream>
#include <stdexcept>
#include <string>

namespace carolo_params {

/** A parameter whose value cannot be used; the message names the parameter's full name. */
class ParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** Throws ParameterError naming full_name unless min_value <= value <= max_value (NaN never passes). */
template <typename T>
void checkRange(const std::string& full_name, const T& value, const T& min_value, const T& max_value) {
  if (!(value >= min_value) || !(value <= max_value)) {
    std::ostringstream msg;
    msg << "parameter '" << full_name << "' = " << value << " is outside [" << min_value << ", " << max_value << "]";
    throw ParameterError(msg.str());
  }
}

}  // namespace carolo_params

#endif  // CAROLO_PARAMS_CHECK_H_
