#ifndef CAROLO_COSTMAP_FOOTPRINT_H_
#define CAROLO_COSTMAP_FOOTPRINT_H_

#include <geometry_msgs/Point.h>
#include <geometry_msgs/Point32.h>
#include <geometry_msgs/Polygon.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace carolo_costmap {
/** A footprint specification that cannot be used; the message names the parameter and the defect. */
class FootprintError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** Smallest distance from the origin to an edge (min_dist) and largest to a vertex (max_dist). */
void calculateMinAndMaxDistances(const std::vector<geometry_msgs::Point>& footprint, double& min_dist,
                                 double& max_dist);

geometry_msgs::Point toPoint(const geometry_msgs::Point32& pt);
geometry_msgs::Point32 toPoint32(const geometry_msgs::Point& pt);
geometry_msgs::Polygon toPolygon(const std::vector<geometry_msgs::Point>& pts);
std::vector<geometry_msgs::Point> toPointVector(const geometry_msgs::Polygon& polygon);

/** The footprint placed at (x, y, theta) in the global frame. */
void transformFootprint(double x, double y, double theta, const std::vector<geometry_msgs::Point>& footprint_spec,
                        std::vector<geometry_msgs::Point>& oriented_footprint);

/**
 * Moves every vertex away from the origin by padding along each axis with the sign of its coordinate;
 * a coordinate that is 0 stays 0 (costmap_2d's padFootprint), so vertices on an axis stay on it.
 */
void padFootprint(std::vector<geometry_msgs::Point>& footprint, double padding);

/** A 16-gon approximating a circle of the given radius (a round robot). */
std::vector<geometry_msgs::Point> makeFootprintFromRadius(double radius);

/**
 * Parses "[[x1, y1], [x2, y2], ...]" (at least 3 points, finite numbers). Throws FootprintError naming
 * param_name and what is wrong.
 */
std::vector<geometry_msgs::Point> parseFootprintString(const std::string& footprint_string,
                                                       const std::string& param_name = "footprint");

/** costmap_2d's signature: false (with an error logged to stderr) on a malformed string. */
bool makeFootprintFromString(const std::string& footprint_string, std::vector<geometry_msgs::Point>& footprint);

/** Checks a parsed polygon (>= 3 points, finite) and throws FootprintError naming param_name otherwise. */
void validateFootprint(const std::vector<geometry_msgs::Point>& footprint, const std::string& param_name);
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_FOOTPRINT_H_
