#include "carolo_teb_planner/yaml_params.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace carolo_teb_planner {

namespace {

// What a scalar is to rosparam. yaml-cpp resolves no plain scalar (it converts any text on request,
// "1e3" and "0x10" to a double alike), so the YAML 1.1 resolution rosparam gets from PyYAML's
// SafeLoader is done here: the same patterns in the same order (bool, float, int, null; the rest
// is a string). Timestamps and rosparam's deg()/rad() are strings here: no stack file uses them.
struct Value {
  enum class Type { kNull, kBool, kInt, kDouble, kString, kMap, kList, kOutOfRange, kUnsupportedTag };
  Type type = Type::kNull;
  bool b = false;
  int i = 0;
  double d = 0.0;
  std::string text;  // the scalar as written, or the tag, for the messages
};

const std::regex kBool("yes|Yes|YES|no|No|NO|true|True|TRUE|false|False|FALSE|on|On|ON|off|Off|OFF");
const std::regex kFloat(
    "[-+]?[0-9][0-9_]*\\.[0-9_]*([eE][-+][0-9]+)?|\\.[0-9][0-9_]*([eE][-+][0-9]+)?|"
    "[-+]?[0-9][0-9_]*(:[0-5]?[0-9])+\\.[0-9_]*|[-+]?\\.(inf|Inf|INF)|\\.(nan|NaN|NAN)");
const std::regex kInt(
    "[-+]?0b[0-1_]+|[-+]?0[0-7_]+|[-+]?(0|[1-9][0-9_]*)|[-+]?0x[0-9a-fA-F_]+|[-+]?[1-9][0-9_]*(:[0-5]?[0-9])+");
const std::regex kNull("~|null|Null|NULL|");

// PyYAML's construct_yaml_int / construct_yaml_float on text matching kInt / kFloat.
std::string withoutSign(std::string text, double& sign) {
  text.erase(std::remove(text.begin(), text.end(), '_'), text.end());
  sign = !text.empty() && text[0] == '-' ? -1.0 : 1.0;
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) text.erase(0, 1);
  return text;
}

double sexagesimal(const std::string& text) {  // "1:30" is 90, "1:30.5" is 90.5
  double value = 0.0;
  std::istringstream parts(text);
  std::string part;
  while (std::getline(parts, part, ':')) value = value * 60.0 + std::stod(part);
  return value;
}

// The int as a double (exact up to 2^53; rosparam's XML-RPC ints are 32 bits anyway).
double constructInt(const std::string& written) {
  double sign;
  const std::string text = withoutSign(written, sign);
  if (text.find(':') != std::string::npos) return sign * sexagesimal(text);
  int base = 10;
  size_t start = 0;
  if (text.rfind("0b", 0) == 0) {
    base = 2, start = 2;
  } else if (text.rfind("0x", 0) == 0) {
    base = 16, start = 2;
  } else if (text.size() > 1 && text[0] == '0') {
    base = 8, start = 1;
  }
  try {
    return sign * static_cast<double>(std::stoull(text.substr(start), nullptr, base));
  } catch (const std::out_of_range&) {
    return sign * std::numeric_limits<double>::infinity();
  }
}

double constructFloat(const std::string& written) {
  double sign;
  const std::string text = withoutSign(written, sign);
  if (text == ".inf" || text == ".Inf" || text == ".INF") return sign * std::numeric_limits<double>::infinity();
  if (text == ".nan" || text == ".NaN" || text == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  if (text.find(':') != std::string::npos) return sign * sexagesimal(text);
  return sign * std::strtod(text.c_str(), nullptr);  // as Python's float(): out of range is inf
}

Value resolve(const YAML::Node& node) {
  Value v;
  if (node.IsMap()) {
    v.type = Value::Type::kMap;
    return v;
  }
  if (node.IsSequence()) {
    v.type = Value::Type::kList;
    return v;
  }
  if (!node.IsScalar()) return v;  // null: an empty value ("key:" with nothing after it)
  v.text = node.Scalar();
  const std::string& tag = node.Tag();
  // "?": a plain scalar, resolved; "!": quoted, a string; explicit tags of the core schema give
  // their type (rosparam's !!int "abc" is an error, as here).
  const auto is = [&](const std::regex& pattern, const char* core_tag) {
    return tag == "?" ? std::regex_match(v.text, pattern) : tag == std::string("tag:yaml.org,2002:") + core_tag;
  };
  const auto checked = [&](const std::regex& pattern, Value::Type type) {
    if (std::regex_match(v.text, pattern)) {
      v.type = type;
    } else {
      v.type = Value::Type::kUnsupportedTag;
      v.text = tag + " " + v.text;
    }
  };
  if (tag == "!" || tag == "tag:yaml.org,2002:str") {
    v.type = Value::Type::kString;
  } else if (is(kBool, "bool")) {
    checked(kBool, Value::Type::kBool);
    v.b = v.text == "yes" || v.text == "Yes" || v.text == "YES" || v.text == "true" || v.text == "True" ||
          v.text == "TRUE" || v.text == "on" || v.text == "On" || v.text == "ON";
  } else if (is(kFloat, "float")) {
    checked(kFloat, Value::Type::kDouble);  // !!float on an int's text is a float in PyYAML; rare, rejected
    if (v.type == Value::Type::kDouble) v.d = constructFloat(v.text);
  } else if (is(kInt, "int")) {
    checked(kInt, Value::Type::kInt);
    if (v.type == Value::Type::kInt) {
      v.d = constructInt(v.text);
      // XML-RPC, rosparam's transport, has 32-bit ints only: a larger one never reaches a node.
      if (v.d < std::numeric_limits<int>::min() || v.d > std::numeric_limits<int>::max())
        v.type = Value::Type::kOutOfRange;
      else
        v.i = static_cast<int>(v.d);
    }
  } else if (is(kNull, "null")) {
    checked(kNull, Value::Type::kNull);
  } else if (tag == "?") {
    v.type = Value::Type::kString;
  } else {
    v.type = Value::Type::kUnsupportedTag;
    v.text = tag;
  }
  return v;
}

std::string describe(const Value& v) {
  switch (v.type) {
    case Value::Type::kNull:
      return "null (an empty value or ~)";
    case Value::Type::kBool:
      return std::string("the bool ") + (v.b ? "true" : "false");
    case Value::Type::kInt:
      return "the int " + v.text;
    case Value::Type::kDouble:
      return "the double " + v.text;
    case Value::Type::kString:
      return "the string '" + v.text + "'";
    case Value::Type::kMap:
      return "a map";
    case Value::Type::kList:
      return "a list";
    case Value::Type::kOutOfRange:
      return "the int " + v.text + " (outside XML-RPC's 32-bit ints)";
    case Value::Type::kUnsupportedTag:
      return "a value with the unsupported tag " + v.text;
  }
  return "?";
}

std::string lineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? "" : " (line " + std::to_string(mark.line + 1) + ")";
}

// The node at path ("a/b/c"; empty components are skipped) below from, nullopt when absent.
std::optional<YAML::Node> walk(const YAML::Node& from, const std::string& path) {
  YAML::Node node = from;
  size_t start = 0;
  while (start <= path.size()) {
    const size_t slash = std::min(path.find('/', start), path.size());
    const std::string key = path.substr(start, slash - start);
    start = slash + 1;
    if (key.empty()) continue;
    if (!node.IsMap()) return std::nullopt;
    const YAML::Node& map = node;  // the const operator[]: the non-const one inserts the key
    const YAML::Node child = map[key];
    if (!child.IsDefined()) return std::nullopt;
    node.reset(child);  // rebinds; assignment would overwrite the node in the document
  }
  return node;
}

// yaml-cpp keeps the first of duplicate keys, PyYAML (rosparam) the last: a duplicate would make the
// tests run another configuration than the robot, so it is an error.
void checkUniqueKeys(const YAML::Node& node, const std::string& origin) {
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) checkUniqueKeys(item, origin);
  } else if (node.IsMap()) {
    std::set<std::string> keys;
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
      if (entry.first.IsScalar() && !keys.insert(key).second)
        throw carolo_params::ParameterError("parameter file '" + origin + "' has the key '" + key + "' twice" +
                                            lineOf(entry.first));
      checkUniqueKeys(entry.second, origin);
    }
  }
}

// The value of name below ns_node as a Value, with the message of a wrong type ready.
struct Lookup {
  std::optional<YAML::Node> node;
  Value value;
};

Lookup lookup(const YAML::Node& ns_node, const std::string& name) {
  Lookup l;
  l.node = walk(ns_node, name);
  if (l.node) l.value = resolve(*l.node);
  return l;
}

carolo_params::ParameterError wrongType(const std::string& full_name, const char* expected, const Lookup& l) {
  return carolo_params::ParameterError("parameter '" + full_name + "' has the wrong type: expected " + expected +
                                       ", got " + describe(l.value) + lineOf(*l.node));
}

// The value of name below ns_node if it is set (nullopt if not); a ParameterError naming the parameter and
// `expected` if its type is none of `accepted`.
std::optional<Value> typedValue(const YAML::Node& ns_node, const YamlParams& params, const std::string& name,
                                std::initializer_list<Value::Type> accepted, const char* expected) {
  const Lookup l = lookup(ns_node, name);
  if (!l.node) return std::nullopt;
  if (std::find(accepted.begin(), accepted.end(), l.value.type) == accepted.end())
    throw wrongType(params.prefix() + "/" + name, expected, l);
  return l.value;
}

}  // namespace

YamlParams::YamlParams(std::shared_ptr<const YAML::Node> ns_node, std::string ns, std::string origin)
    : ns_node_(std::move(ns_node)), ns_(std::move(ns)), origin_(std::move(origin)) {}

YamlParams YamlParams::parse(const std::string& text, const std::string& ns, const std::string& origin) {
  const YAML::Node root = [&] {
    try {
      return YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw carolo_params::ParameterError("cannot parse parameter file '" + origin + "' (namespace '" + ns +
                                          "'): line " + std::to_string(e.mark.line + 1) + ", column " +
                                          std::to_string(e.mark.column + 1) + ": " + e.msg);
    }
  }();
  checkUniqueKeys(root, origin);
  std::optional<YAML::Node> ns_node = walk(root, ns);
  // An empty document is an empty top level; a named namespace must be a map.
  const bool top_level = ns.find_first_not_of('/') == std::string::npos;
  if (!ns_node || !(ns_node->IsMap() || (top_level && ns_node->IsNull())))
    throw carolo_params::ParameterError("parameter file '" + origin + "' has no namespace '" + ns + "'");
  return YamlParams(std::make_shared<const YAML::Node>(*ns_node), ns, origin);
}

YamlParams YamlParams::load(const std::string& path, const std::string& ns) {
  std::ifstream in(path);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad())
    throw carolo_params::ParameterError("cannot read parameter file '" + path + "' (namespace '" + ns + "')");
  return parse(text.str(), ns, path);
}

bool YamlParams::has(const std::string& name) const {
  return walk(*ns_node_, name).has_value();
}

bool YamlParams::get(const std::string& name, double& value) const {
  const auto v = typedValue(*ns_node_, *this, name, {Value::Type::kDouble, Value::Type::kInt}, "a double");
  if (v) value = v->d;  // an int is a double, as in carolo_params::read
  return v.has_value();
}

bool YamlParams::get(const std::string& name, int& value) const {
  const auto v = typedValue(*ns_node_, *this, name, {Value::Type::kInt}, "an int");
  if (v) value = v->i;
  return v.has_value();
}

bool YamlParams::get(const std::string& name, bool& value) const {
  const auto v = typedValue(*ns_node_, *this, name, {Value::Type::kBool}, "a bool");
  if (v) value = v->b;
  return v.has_value();
}

bool YamlParams::get(const std::string& name, std::string& value) const {
  const auto v = typedValue(*ns_node_, *this, name, {Value::Type::kString}, "a string");
  if (v) value = v->text;
  return v.has_value();
}

std::vector<Eigen::Vector2d> YamlParams::readPoints(const std::string& name) const {
  std::vector<Eigen::Vector2d> points;
  const std::optional<YAML::Node> node = walk(*ns_node_, name);
  if (!node) return points;
  const std::string full = prefix() + "/" + name;
  if (!node->IsSequence())
    throw carolo_params::ParameterError("parameter '" + full + "' must be a list of [x, y]" + lineOf(*node));
  for (size_t i = 0; i < node->size(); ++i) {
    const YAML::Node& point = (*node)[i];
    const auto number = [](const YAML::Node& n, double& out) {
      const Value v = resolve(n);
      out = v.d;
      return v.type == Value::Type::kDouble || v.type == Value::Type::kInt;
    };
    double x, y;
    if (!point.IsSequence() || point.size() != 2 || !number(point[0], x) || !number(point[1], y))
      throw carolo_params::ParameterError("parameter '" + full + "[" + std::to_string(i) + "]' must be [x, y]" +
                                          lineOf(point));
    points.emplace_back(x, y);
  }
  return points;
}

}  // namespace carolo_teb_planner
