// A configuration struct's reconfigurable members as a table of (parameter name, member pointer),
// ROS-free: the request of a dynamic_reconfigure server as name -> value, read from and written into
// the struct with the workspace's errors (an unknown name, a wrong type). The planners' reconfigure
// cores share it; each adds its own checks after the values are in.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "carolo_params/check.h"

namespace carolo_params {

using ReconfigureValue = std::variant<bool, int, double>;
using ReconfigureValues = std::map<std::string, ReconfigureValue>;

template <typename S>
struct ReconfigureField {
  const char* name;
  std::variant<bool S::*, int S::*, double S::*> member;
};

template <typename S, std::size_t N>
std::vector<std::string> fieldNames(const ReconfigureField<S> (&fields)[N]) {
  std::vector<std::string> names;
  for (const auto& f : fields) names.emplace_back(f.name);
  return names;
}

template <typename S, std::size_t N>
ReconfigureValues fieldValues(const S& s, const ReconfigureField<S> (&fields)[N]) {
  ReconfigureValues values;
  for (const auto& f : fields) std::visit([&](auto member) { values[f.name] = ReconfigureValue(s.*member); }, f.member);
  return values;
}

// s with values set (an int is accepted for a double); throws ParameterError naming prefix/<name> for
// a name the table lacks or a value of the wrong type.
template <typename S, std::size_t N>
void setFields(S& s, const ReconfigureValues& values, const ReconfigureField<S> (&fields)[N],
               const std::string& prefix) {
  const auto full = [&](const std::string& name) { return prefix.empty() ? name : prefix + "/" + name; };
  for (const auto& [name, value] : values) {
    const ReconfigureField<S>* field = nullptr;
    for (const auto& f : fields)
      if (name == f.name) field = &f;
    if (!field) throw ParameterError("parameter '" + full(name) + "' is not reconfigurable");
    std::visit(
        [&, &name = name, &value = value](auto member) {
          using T = std::decay_t<decltype(s.*member)>;
          if (const T* v = std::get_if<T>(&value)) {
            s.*member = *v;
          } else if (std::is_same_v<T, double> && std::holds_alternative<int>(value)) {
            s.*member = static_cast<T>(std::get<int>(value));
          } else {
            throw ParameterError("parameter '" + full(name) + "' has the wrong type");
          }
        },
        field->member);
  }
}

}  // namespace carolo_params
