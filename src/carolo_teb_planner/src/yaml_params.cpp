#include "carolo_teb_planner/yaml_params.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

namespace carolo_teb_planner {

namespace {

struct Line {
  int indent;
  std::string text;  // without indentation, comment and trailing blanks
  int number;        // 1-based, for the messages
};

class Parser {
 public:
  Parser(const std::string& text, std::string origin) : origin_(std::move(origin)) { split(text); }

  YamlNode document() {
    YamlNode root;
    root.kind = YamlNode::Kind::kMap;
    if (lines_.empty()) return root;
    size_t i = 0;
    root = block(i, lines_[0].indent);
    if (i < lines_.size()) fail(lines_[i], "unexpected indentation");
    return root;
  }

 private:
  [[noreturn]] void fail(const Line& line, const std::string& what) const {
    throw std::runtime_error(origin_ + ":" + std::to_string(line.number) + ": " + what + " in '" + line.text + "'");
  }

  // Lines without comments and blank lines; a flow collection open at the end of a line continues on
  // the next ones.
  void split(const std::string& text) {
    std::istringstream in(text);
    std::string raw;
    int number = 0;
    while (std::getline(in, raw)) {
      ++number;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      std::string content;
      char quote = 0;
      for (size_t k = 0; k < raw.size(); ++k) {
        const char ch = raw[k];
        if (quote) {
          if (ch == quote) quote = 0;
        } else if (ch == '"' || ch == '\'') {
          quote = ch;
        } else if (ch == '#' && (k == 0 || raw[k - 1] == ' ' || raw[k - 1] == '\t')) {
          break;
        }
        content += ch;
      }
      while (!content.empty() && (content.back() == ' ' || content.back() == '\t')) content.pop_back();
      const size_t first = content.find_first_not_of(' ');
      if (first == std::string::npos) continue;
      const Line line{static_cast<int>(first), content.substr(first), number};
      if (line.text[0] == '\t' || content.find('\t') < first) fail(line, "tab in the indentation");
      if (!lines_.empty() && open_brackets_ > 0) {
        lines_.back().text += " " + line.text;
      } else {
        lines_.push_back(line);
      }
      for (char ch : line.text) {  // quotes are rare in the stack's files: brackets in quotes are not counted
        if (ch == '[' || ch == '{') ++open_brackets_;
        if (ch == ']' || ch == '}') --open_brackets_;
      }
    }
    if (open_brackets_ != 0 && !lines_.empty()) fail(lines_.back(), "unbalanced brackets");
  }

  static bool startsSequenceItem(const std::string& text) { return text == "-" || text.rfind("- ", 0) == 0; }

  // A block mapping or block sequence whose lines start at column indent.
  YamlNode block(size_t& i, int indent) {
    YamlNode node;
    if (startsSequenceItem(lines_[i].text)) {
      node.kind = YamlNode::Kind::kList;
      while (i < lines_.size() && lines_[i].indent == indent && startsSequenceItem(lines_[i].text)) {
        const Line& line = lines_[i++];
        const std::string item = line.text.size() > 2 ? line.text.substr(2) : "";
        if (item.empty()) {
          if (i >= lines_.size() || lines_[i].indent <= indent) fail(line, "empty sequence item");
          node.list.push_back(block(i, lines_[i].indent));
        } else {
          if (keyEnd(item) != std::string::npos && item[0] != '{' && item[0] != '[')
            fail(line, "block mapping in a sequence item (unsupported; use a flow mapping {key: value})");
          node.list.push_back(flowValue(line, item));
        }
      }
      return node;
    }
    node.kind = YamlNode::Kind::kMap;
    std::set<std::string> keys;
    while (i < lines_.size() && lines_[i].indent == indent) {
      const Line& line = lines_[i++];
      if (startsSequenceItem(line.text)) fail(line, "sequence item in a mapping");
      const size_t colon = keyEnd(line.text);
      if (colon == std::string::npos) fail(line, "expected 'key: value'");
      std::string key = trim(line.text.substr(0, colon));
      if (key.size() >= 2 && (key[0] == '"' || key[0] == '\'') && key.back() == key[0])
        key = key.substr(1, key.size() - 2);
      if (!keys.insert(key).second) fail(line, "duplicate key '" + key + "'");
      const std::string rest = trim(line.text.substr(colon + 1));
      YamlNode value;
      if (!rest.empty()) {
        value = flowValue(line, rest);
      } else if (i < lines_.size() &&
                 (lines_[i].indent > indent || (lines_[i].indent == indent && startsSequenceItem(lines_[i].text)))) {
        value = block(i, lines_[i].indent);
      }  // else an empty scalar: null
      node.map.emplace_back(key, std::move(value));
    }
    if (i < lines_.size() && lines_[i].indent > indent) fail(lines_[i], "unexpected indentation");
    return node;
  }

  // The ':' ending a block mapping key (followed by a blank or the end), outside quotes and brackets.
  static size_t keyEnd(const std::string& text) {
    char quote = 0;
    int depth = 0;
    for (size_t k = 0; k < text.size(); ++k) {
      const char ch = text[k];
      if (quote) {
        if (ch == quote) quote = 0;
      } else if (ch == '"' || ch == '\'') {
        quote = ch;
      } else if (ch == '[' || ch == '{') {
        ++depth;
      } else if (ch == ']' || ch == '}') {
        --depth;
      } else if (ch == ':' && depth == 0 && (k + 1 == text.size() || text[k + 1] == ' ')) {
        return k;
      }
    }
    return std::string::npos;
  }

  static std::string trim(const std::string& s) {
    const size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  }

  YamlNode flowValue(const Line& line, const std::string& text) {
    size_t pos = 0;
    YamlNode node = flow(line, text, pos, false);
    skipBlanks(text, pos);
    if (pos != text.size()) fail(line, "unexpected text after the value");
    return node;
  }

  static void skipBlanks(const std::string& s, size_t& pos) {
    while (pos < s.size() && s[pos] == ' ') ++pos;
  }

  // A flow value from text[pos]; in_flow: inside [] or {}, where ',', ']', '}' and ': ' end a plain scalar.
  YamlNode flow(const Line& line, const std::string& text, size_t& pos, bool in_flow) {
    skipBlanks(text, pos);
    YamlNode node;
    if (pos >= text.size()) return node;
    const char ch = text[pos];
    if (ch == '{' || ch == '[') {
      const bool is_map = ch == '{';
      const char close = is_map ? '}' : ']';
      node.kind = is_map ? YamlNode::Kind::kMap : YamlNode::Kind::kList;
      ++pos;
      skipBlanks(text, pos);
      if (pos < text.size() && text[pos] == close) {
        ++pos;
        return node;
      }
      while (true) {
        if (is_map) {
          YamlNode key = flow(line, text, pos, true);
          skipBlanks(text, pos);
          if (key.kind != YamlNode::Kind::kScalar || pos >= text.size() || text[pos] != ':')
            fail(line, "expected 'key: value' in a flow mapping");
          ++pos;
          if (node.find(key.scalar)) fail(line, "duplicate key '" + key.scalar + "'");
          node.map.emplace_back(key.scalar, flow(line, text, pos, true));
        } else {
          node.list.push_back(flow(line, text, pos, true));
        }
        skipBlanks(text, pos);
        if (pos >= text.size()) fail(line, "unterminated flow collection");
        if (text[pos] == ',') {
          ++pos;
          continue;
        }
        if (text[pos] != close) fail(line, std::string("expected ',' or '") + close + "'");
        ++pos;
        return node;
      }
    }
    if (ch == '"' || ch == '\'') {
      ++pos;
      node.quoted = true;
      while (true) {
        if (pos >= text.size()) fail(line, "unterminated quoted scalar");
        const char c = text[pos++];
        if (c == ch) {
          if (ch == '\'' && pos < text.size() && text[pos] == '\'') {  // '' is a quote in single quotes
            node.scalar += '\'';
            ++pos;
            continue;
          }
          return node;
        }
        if (c == '\\' && ch == '"' && pos < text.size()) {
          node.scalar += text[pos++];
          continue;
        }
        node.scalar += c;
      }
    }
    if (std::string("&*!|>%@`").find(ch) != std::string::npos)
      fail(line, std::string("unsupported YAML construct '") + ch + "'");
    size_t end = pos;
    while (end < text.size()) {
      const char c = text[end];
      if (in_flow && (c == ',' || c == ']' || c == '}')) break;
      if (in_flow && c == ':' &&
          (end + 1 == text.size() || std::string(" ,]}").find(text[end + 1]) != std::string::npos))
        break;
      ++end;
    }
    node.scalar = trim(text.substr(pos, end - pos));
    pos = end;
    return node;
  }

  std::string origin_;
  std::vector<Line> lines_;
  int open_brackets_ = 0;
};

bool isNull(const YamlNode& node) {
  return node.kind == YamlNode::Kind::kScalar && !node.quoted &&
         (node.scalar.empty() || node.scalar == "~" || node.scalar == "null" || node.scalar == "Null" ||
          node.scalar == "NULL");
}

const YamlNode* walk(const YamlNode& from, const std::string& path) {
  const YamlNode* node = &from;
  size_t start = 0;
  while (node && start <= path.size()) {
    const size_t slash = path.find('/', start);
    const std::string key = path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (!key.empty()) node = node->find(key);
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return node;
}

}  // namespace

const YamlNode* YamlNode::find(const std::string& key) const {
  if (kind != Kind::kMap) return nullptr;
  for (const auto& [k, v] : map)
    if (k == key) return &v;
  return nullptr;
}

YamlNode parseYaml(const std::string& text, const std::string& origin) {
  return Parser(text, origin).document();
}

YamlParams YamlParams::parse(const std::string& text, const std::string& ns, const std::string& origin) {
  std::shared_ptr<const YamlNode> root;
  try {
    root = std::make_shared<const YamlNode>(parseYaml(text, origin));
  } catch (const std::runtime_error& e) {
    throw carolo_params::ParameterError(std::string("cannot parse parameter file: ") + e.what());
  }
  const YamlNode* ns_node = walk(*root, ns);
  if (!ns_node || ns_node->kind != YamlNode::Kind::kMap)
    throw carolo_params::ParameterError("parameter file '" + origin + "' has no namespace '" + ns + "'");
  return YamlParams(root, ns_node, ns, origin);
}

YamlParams YamlParams::load(const std::string& path, const std::string& ns) {
  std::ifstream in(path);
  if (!in) throw carolo_params::ParameterError("cannot read parameter file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), ns, path);
}

const YamlNode* YamlParams::lookup(const std::string& name) const {
  return walk(*ns_node_, name);
}

carolo_params::ParameterError YamlParams::wrongType(const std::string& name) const {
  return carolo_params::ParameterError("parameter '" + prefix() + "/" + name + "' has the wrong type");
}

// The types rosparam (PyYAML, YAML 1.1) gives plain scalars: int, float, bool, else string.
bool YamlParams::convert(const YamlNode& node, double& value) {
  if (node.kind != YamlNode::Kind::kScalar || node.quoted || node.scalar.empty()) return false;
  const char* begin = node.scalar.c_str();
  char* end = nullptr;
  errno = 0;
  const double parsed = std::strtod(begin, &end);
  if (end != begin + node.scalar.size() || errno == ERANGE) return false;
  // strtod also reads "nan", "inf" and hex: PyYAML reads those as strings (.nan, .inf are its floats).
  for (char c : node.scalar)
    if (std::string("0123456789+-.eE").find(c) == std::string::npos) return false;
  value = parsed;
  return true;
}

bool YamlParams::convert(const YamlNode& node, int& value) {
  if (node.kind != YamlNode::Kind::kScalar || node.quoted || node.scalar.empty()) return false;
  for (size_t k = 0; k < node.scalar.size(); ++k)
    if (!std::isdigit(static_cast<unsigned char>(node.scalar[k])) &&
        !(k == 0 && (node.scalar[k] == '-' || node.scalar[k] == '+')))
      return false;
  errno = 0;
  const long parsed = std::strtol(node.scalar.c_str(), nullptr, 10);
  if (errno == ERANGE || parsed < std::numeric_limits<int>::min() || parsed > std::numeric_limits<int>::max())
    return false;
  value = static_cast<int>(parsed);
  return true;
}

bool YamlParams::convert(const YamlNode& node, bool& value) {
  if (node.kind != YamlNode::Kind::kScalar || node.quoted) return false;
  static const std::set<std::string> kTrue{"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"};
  static const std::set<std::string> kFalse{"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"};
  if (kTrue.count(node.scalar)) {
    value = true;
    return true;
  }
  if (kFalse.count(node.scalar)) {
    value = false;
    return true;
  }
  return false;
}

bool YamlParams::convert(const YamlNode& node, std::string& value) {
  if (node.kind != YamlNode::Kind::kScalar || isNull(node)) return false;
  double as_number;
  bool as_bool;
  if (!node.quoted && (convert(node, as_number) || convert(node, as_bool))) return false;
  value = node.scalar;
  return true;
}

std::vector<Eigen::Vector2d> YamlParams::readPoints(const std::string& name) const {
  const YamlNode* node = lookup(name);
  std::vector<Eigen::Vector2d> points;
  if (!node) return points;
  const std::string full = prefix() + "/" + name;
  if (node->kind != YamlNode::Kind::kList)
    throw carolo_params::ParameterError("parameter '" + full + "' must be a list of [x, y]");
  for (size_t i = 0; i < node->list.size(); ++i) {
    const YamlNode& point = node->list[i];
    double x, y;
    if (point.kind != YamlNode::Kind::kList || point.list.size() != 2 || !convert(point.list[0], x) ||
        !convert(point.list[1], y))
      throw carolo_params::ParameterError("parameter '" + full + "[" + std::to_string(i) + "]' must be [x, y]");
    points.emplace_back(x, y);
  }
  return points;
}

}  // namespace carolo_teb_planner
