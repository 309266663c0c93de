#ifndef CAROLO_COSTMAP_LAYERED_COSTMAP_H_
#define CAROLO_COSTMAP_LAYERED_COSTMAP_H_

#include <geometry_msgs/Point.h>
#include <boost/shared_ptr.hpp>

#include <string>
#include <vector>

#include <carolo_costmap/cost_values.h>
#include <carolo_costmap/costmap_2d.h>
#include <carolo_costmap/layer.h>

namespace carolo_costmap {
/**
 * The master grid and the ordered list of layer plugins that produce it, as costmap_2d's
 * LayeredCostmap. In rolling-window mode updateMap() recentres the window on the robot (snapped
 * to whole cells, so world-anchored cells keep their contents) before asking the layers.
 */
class LayeredCostmap {
 public:
  LayeredCostmap(std::string global_frame, bool rolling_window, bool track_unknown);
  ~LayeredCostmap();

  /** One update cycle: move the window (if rolling), collect bounds, reset the window, apply layers. */
  void updateMap(double robot_x, double robot_y, double robot_yaw);

  const std::string& getGlobalFrameID() const noexcept { return global_frame_; }

  void resizeMap(unsigned int size_x, unsigned int size_y, double resolution, double origin_x, double origin_y,
                 bool size_locked = false);

  /** World-coordinate bounds changed by the last updateMap(). */
  void getUpdatedBounds(double& minx, double& miny, double& maxx, double& maxy) const {
    minx = minx_;
    miny = miny_;
    maxx = maxx_;
    maxy = maxy_;
  }

  /** True when every enabled layer is current. */
  bool isCurrent();

  Costmap2D* getCostmap() { return &costmap_; }

  bool isRolling() const { return rolling_window_; }
  bool isTrackingUnknown() const { return costmap_.getDefaultValue() == NO_INFORMATION; }

  std::vector<boost::shared_ptr<Layer> >* getPlugins() { return &plugins_; }
  void addPlugin(boost::shared_ptr<Layer> plugin) { plugins_.push_back(plugin); }

  bool isSizeLocked() const { return size_locked_; }

  /** Cell window [x0, xn) × [y0, yn) written by the last updateMap(). */
  void getBounds(unsigned int* x0, unsigned int* xn, unsigned int* y0, unsigned int* yn) const {
    *x0 = bx0_;
    *xn = bxn_;
    *y0 = by0_;
    *yn = byn_;
  }

  bool isInitialized() const { return initialized_; }

  /** Sets the (already padded) footprint in the robot frame, updates the radii, tells the layers. */
  void setFootprint(const std::vector<geometry_msgs::Point>& footprint_spec);
  const std::vector<geometry_msgs::Point>& getFootprint() const { return footprint_; }

  /** Distance from the robot centre to the farthest footprint vertex. */
  double getCircumscribedRadius() const { return circumscribed_radius_; }
  /** Distance from the robot centre to the nearest footprint edge. */
  double getInscribedRadius() const { return inscribed_radius_; }

 private:
  Costmap2D costmap_;
  std::string global_frame_;
  bool rolling_window_;
  bool current_;
  double minx_, miny_, maxx_, maxy_;
  unsigned int bx0_, bxn_, by0_, byn_;
  std::vector<boost::shared_ptr<Layer> > plugins_;
  bool initialized_;
  bool size_locked_;
  double circumscribed_radius_, inscribed_radius_;
  std::vector<geometry_msgs::Point> footprint_;
};
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_LAYERED_COSTMAP_H_
