#ifndef CAROLO_COSTMAP_COSTMAP_2D_PUBLISHER_H_
#define CAROLO_COSTMAP_COSTMAP_2D_PUBLISHER_H_

#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <array>
#include <cstdint>
#include <string>

#include <carolo_costmap/costmap_2d.h>

namespace carolo_costmap {
/** costmap_2d's cost → OccupancyGrid table: 0 → 0, 1..252 → 1..98, 253 → 99, 254 → 100, 255 → −1. */
int8_t costToOccupancy(unsigned char cost);

/** The master grid (or a window of it) as OccupancyGrid data, row-major like the grid. */
void fillOccupancyData(const Costmap2D& costmap, unsigned int x0, unsigned int y0, unsigned int xn, unsigned int yn,
                       std::vector<int8_t>& data);

/**
 * Publishes a Costmap2D as nav_msgs/OccupancyGrid on <topic_name> (latched, full) and as
 * map_msgs/OccupancyGridUpdate on <topic_name>_updates (the window changed since the last
 * publication). A full grid goes out whenever size, resolution or origin changed (every move of a
 * rolling window), or always with always_send_full_costmap.
 */
class Costmap2DPublisher {
 public:
  Costmap2DPublisher(ros::NodeHandle* ros_node, Costmap2D* costmap, std::string global_frame, std::string topic_name,
                     bool always_send_full_costmap = false);

  /** Grows the window to publish in the next partial update (cells [x0, xn) × [y0, yn)). */
  void updateBounds(unsigned int x0, unsigned int xn, unsigned int y0, unsigned int yn);

  /** Publishes what changed since the last call; the caller must hold the costmap's mutex. */
  void publishCostmap();

  bool active() const { return active_; }

 private:
  void prepareGrid();

  ros::NodeHandle* node_;
  Costmap2D* costmap_;
  std::string global_frame_;
  unsigned int x0_, xn_, y0_, yn_;
  double saved_origin_x_, saved_origin_y_;
  bool active_;
  bool always_send_full_costmap_;
  ros::Publisher costmap_pub_;
  ros::Publisher costmap_update_pub_;
  nav_msgs::OccupancyGrid grid_;
};
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_COSTMAP_2D_PUBLISHER_H_
