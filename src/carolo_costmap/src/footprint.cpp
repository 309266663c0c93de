#include <carolo_costmap/footprint.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <sstream>

namespace carolo_costmap {
namespace {
double distanceToSegment(double px, double py, double x0, double y0, double x1, double y1) {
  const double dx = x1 - x0;
  const double dy = y1 - y0;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((px - x0) * dx + (py - y0) * dy) / len2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  return std::hypot(px - (x0 + t * dx), py - (y0 + t * dy));
}

geometry_msgs::Point makePoint(double x, double y) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = 0.0;
  return p;
}
}  // namespace

void calculateMinAndMaxDistances(const std::vector<geometry_msgs::Point>& footprint, double& min_dist,
                                 double& max_dist) {
  min_dist = std::numeric_limits<double>::max();
  max_dist = 0.0;
  if (footprint.empty()) {
    min_dist = 0.0;
    return;
  }
  for (size_t i = 0; i < footprint.size(); ++i) {
    const auto& a = footprint[i];
    const auto& b = footprint[(i + 1) % footprint.size()];
    min_dist = std::min(min_dist, distanceToSegment(0.0, 0.0, a.x, a.y, b.x, b.y));
    max_dist = std::max(max_dist, std::hypot(a.x, a.y));
  }
}

geometry_msgs::Point toPoint(const geometry_msgs::Point32& pt) {
  return makePoint(pt.x, pt.y);
}

geometry_msgs::Point32 toPoint32(const geometry_msgs::Point& pt) {
  geometry_msgs::Point32 p;
  p.x = static_cast<float>(pt.x);
  p.y = static_cast<float>(pt.y);
  p.z = static_cast<float>(pt.z);
  return p;
}

geometry_msgs::Polygon toPolygon(const std::vector<geometry_msgs::Point>& pts) {
  geometry_msgs::Polygon polygon;
  for (const auto& p : pts) polygon.points.push_back(toPoint32(p));
  return polygon;
}

std::vector<geometry_msgs::Point> toPointVector(const geometry_msgs::Polygon& polygon) {
  std::vector<geometry_msgs::Point> pts;
  for (const auto& p : polygon.points) pts.push_back(toPoint(p));
  return pts;
}

void transformFootprint(double x, double y, double theta, const std::vector<geometry_msgs::Point>& footprint_spec,
                        std::vector<geometry_msgs::Point>& oriented_footprint) {
  oriented_footprint.clear();
  const double cos_th = std::cos(theta);
  const double sin_th = std::sin(theta);
  for (const auto& p : footprint_spec)
    oriented_footprint.push_back(makePoint(x + (p.x * cos_th - p.y * sin_th), y + (p.x * sin_th + p.y * cos_th)));
}

namespace {
// -1, 0 or +1: a coordinate that is exactly 0 stays 0 when padded (copysign would move it by +padding).
double sign0(double value) {
  return value < 0.0 ? -1.0 : (value > 0.0 ? 1.0 : 0.0);
}
}  // namespace

void padFootprint(std::vector<geometry_msgs::Point>& footprint, double padding) {
  for (auto& p : footprint) {
    p.x += sign0(p.x) * padding;
    p.y += sign0(p.y) * padding;
  }
}

std::vector<geometry_msgs::Point> makeFootprintFromRadius(double radius) {
  std::vector<geometry_msgs::Point> points;
  const int num_points = 16;
  for (int i = 0; i < num_points; ++i) {
    const double angle = i * 2.0 * M_PI / num_points;
    points.push_back(makePoint(radius * std::cos(angle), radius * std::sin(angle)));
  }
  return points;
}

void validateFootprint(const std::vector<geometry_msgs::Point>& footprint, const std::string& param_name) {
  if (footprint.size() < 3) {
    std::ostringstream msg;
    msg << "parameter '" << param_name << "': a footprint needs at least 3 points, got " << footprint.size();
    throw FootprintError(msg.str());
  }
  for (size_t i = 0; i < footprint.size(); ++i) {
    if (!std::isfinite(footprint[i].x) || !std::isfinite(footprint[i].y)) {
      std::ostringstream msg;
      msg << "parameter '" << param_name << "': point " << i << " is not finite";
      throw FootprintError(msg.str());
    }
  }
}

namespace {
class FootprintStringParser {
 public:
  FootprintStringParser(const std::string& text, const std::string& param_name) : text_(text), param_(param_name) {}

  std::vector<geometry_msgs::Point> parse() {
    std::vector<geometry_msgs::Point> points;
    expect('[');
    skipSpaces();
    if (peek() == ']') {
      ++pos_;
    } else {
      while (true) {
        points.push_back(parsePoint(points.size()));
        skipSpaces();
        if (peek() == ',') {
          ++pos_;
          continue;
        }
        expect(']');
        break;
      }
    }
    skipSpaces();
    if (pos_ != text_.size()) fail("unexpected text after the closing ']'");
    validateFootprint(points, param_);
    return points;
  }

 private:
  geometry_msgs::Point parsePoint(size_t index) {
    expect('[');
    const double x = parseNumber(index, "x");
    expect(',');
    const double y = parseNumber(index, "y");
    skipSpaces();
    if (peek() == ',') {
      std::ostringstream msg;
      msg << "point " << index << " has more than 2 coordinates";
      fail(msg.str());
    }
    expect(']');
    return makePoint(x, y);
  }

  double parseNumber(size_t index, const char* coordinate) {
    skipSpaces();
    const char* begin = text_.c_str() + pos_;
    char* end = nullptr;
    const double value = std::strtod(begin, &end);
    if (end == begin) {
      std::ostringstream msg;
      msg << "point " << index << ": " << coordinate << " is not a number";
      fail(msg.str());
    }
    pos_ += static_cast<size_t>(end - begin);
    return value;
  }

  void skipSpaces() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }

  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }

  void expect(char c) {
    skipSpaces();
    if (peek() != c) {
      std::ostringstream msg;
      msg << "expected '" << c << "' at character " << pos_;
      fail(msg.str());
    }
    ++pos_;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw FootprintError("parameter '" + param_ + "': cannot parse footprint \"" + text_ + "\": " + what +
                         " (expected [[x1, y1], [x2, y2], ...])");
  }

  const std::string& text_;
  const std::string& param_;
  size_t pos_ = 0;
};
}  // namespace

std::vector<geometry_msgs::Point> parseFootprintString(const std::string& footprint_string,
                                                       const std::string& param_name) {
  return FootprintStringParser(footprint_string, param_name).parse();
}

bool makeFootprintFromString(const std::string& footprint_string, std::vector<geometry_msgs::Point>& footprint) {
  try {
    footprint = parseFootprintString(footprint_string);
    return true;
  } catch (const FootprintError& e) {
    std::cerr << e.what() << std::endl;
    return false;
  }
}
}  // namespace carolo_costmap
