#ifndef CAROLO_SLAM_MAP_IO_H_
#define CAROLO_SLAM_MAP_IO_H_

#include <cstdint>
#include <string>
#include <vector>

namespace carolo_slam {

/** An occupancy grid as nav_msgs/OccupancyGrid holds it: row-major from the origin, -1 unknown, 0..100. */
struct OccupancyMap {
  double resolution = 0.05;
  double origin_x = 0.0;  // pose of cell (0, 0)'s corner in the map frame
  double origin_y = 0.0;
  double origin_yaw = 0.0;
  int width = 0;
  int height = 0;
  std::vector<int8_t> data;
};

/**
 * Writes base_path.pgm and base_path.yaml in map_server's format (trinary: occupied 0, free 254,
 * unknown 205; negate 0, occupied_thresh 0.65, free_thresh 0.196). Returns false with a reason on failure.
 */
bool saveMap(const OccupancyMap& map, const std::string& base_path, std::string* error);

/** Reads a map_server YAML (image, resolution, origin, negate, occupied_thresh, free_thresh) and its PGM. */
bool loadMap(const std::string& yaml_path, OccupancyMap* map, std::string* error);

}  // namespace carolo_slam

#endif  // CAROLO_SLAM_MAP_IO_H_
