// A dynamic_reconfigure generated Config and the name -> value form of reconfigure_fields.h, both ways
// (through the Config's message form, which lists every parameter by type).
#pragma once

#include <variant>

#include <dynamic_reconfigure/Config.h>

#include "carolo_params/reconfigure_fields.h"

namespace carolo_params {

template <typename Config>
ReconfigureValues valuesOfConfig(const Config& config) {
  dynamic_reconfigure::Config msg;
  config.__toMessage__(msg);
  ReconfigureValues values;
  for (const auto& b : msg.bools) values[b.name] = static_cast<bool>(b.value);
  for (const auto& i : msg.ints) values[i.name] = static_cast<int>(i.value);
  for (const auto& d : msg.doubles) values[d.name] = d.value;
  return values;
}

// The Config holding values (the Config's defaults for names values lacks).
template <typename Config>
Config configOfValues(const ReconfigureValues& values) {
  dynamic_reconfigure::Config msg;
  for (const auto& [name, value] : values) {
    if (const bool* b = std::get_if<bool>(&value)) {
      dynamic_reconfigure::BoolParameter p;
      p.name = name;
      p.value = *b;
      msg.bools.push_back(p);
    } else if (const int* i = std::get_if<int>(&value)) {
      dynamic_reconfigure::IntParameter p;
      p.name = name;
      p.value = *i;
      msg.ints.push_back(p);
    } else {
      dynamic_reconfigure::DoubleParameter p;
      p.name = name;
      p.value = std::get<double>(value);
      msg.doubles.push_back(p);
    }
  }
  Config config = Config::__getDefault__();
  config.__fromMessage__(msg);
  return config;
}

}  // namespace carolo_params
