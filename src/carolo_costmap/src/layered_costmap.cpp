#include <carolo_costmap/footprint.h>
#include <carolo_costmap/layered_costmap.h>

#include <limits>

namespace carolo_costmap {
LayeredCostmap::LayeredCostmap(std::string global_frame, bool rolling_window, bool track_unknown)
    : costmap_(),
      global_frame_(std::move(global_frame)),
      rolling_window_(rolling_window),
      current_(false),
      minx_(0.0),
      miny_(0.0),
      maxx_(0.0),
      maxy_(0.0),
      bx0_(0),
      bxn_(0),
      by0_(0),
      byn_(0),
      initialized_(false),
      size_locked_(false),
      circumscribed_radius_(1.0),
      inscribed_radius_(0.1) {
  costmap_.setDefaultValue(track_unknown ? NO_INFORMATION : FREE_SPACE);
}

LayeredCostmap::~LayeredCostmap() {
  // Layers may still reference the master grid while they shut down; destroy them first.
  plugins_.clear();
}

void LayeredCostmap::resizeMap(unsigned int size_x, unsigned int size_y, double resolution, double origin_x,
                               double origin_y, bool size_locked) {
  std::lock_guard<Costmap2D::mutex_t> lock(*costmap_.getMutex());
  size_locked_ = size_locked;
  costmap_.resizeMap(size_x, size_y, resolution, origin_x, origin_y);
  for (auto& plugin : plugins_) plugin->matchSize();
}

void LayeredCostmap::updateMap(double robot_x, double robot_y, double robot_yaw) {
  std::lock_guard<Costmap2D::mutex_t> lock(*costmap_.getMutex());

  if (rolling_window_) {
    const double new_origin_x = robot_x - costmap_.getSizeInMetersX() / 2;
    const double new_origin_y = robot_y - costmap_.getSizeInMetersY() / 2;
    costmap_.updateOrigin(new_origin_x, new_origin_y);
  }

  if (plugins_.empty()) return;

  minx_ = miny_ = std::numeric_limits<double>::max();
  maxx_ = maxy_ = -std::numeric_limits<double>::max();

  for (auto& plugin : plugins_) {
    if (!plugin->isEnabled()) continue;
    plugin->updateBounds(robot_x, robot_y, robot_yaw, &minx_, &miny_, &maxx_, &maxy_);
  }

  if (!(minx_ <= maxx_) || !(miny_ <= maxy_)) {
    bx0_ = bxn_ = by0_ = byn_ = 0;
    initialized_ = true;
    return;
  }

  int x0, xn, y0, yn;
  costmap_.worldToMapEnforceBounds(minx_, miny_, x0, y0);
  costmap_.worldToMapEnforceBounds(maxx_, maxy_, xn, yn);
  x0 = std::max(0, x0);
  xn = std::min(static_cast<int>(costmap_.getSizeInCellsX()), xn + 1);
  y0 = std::max(0, y0);
  yn = std::min(static_cast<int>(costmap_.getSizeInCellsY()), yn + 1);

  if (xn < x0 || yn < y0) return;

  costmap_.resetMap(x0, y0, xn, yn);
  for (auto& plugin : plugins_) {
    if (plugin->isEnabled()) plugin->updateCosts(costmap_, x0, y0, xn, yn);
  }

  bx0_ = x0;
  bxn_ = xn;
  by0_ = y0;
  byn_ = yn;
  initialized_ = true;
}

bool LayeredCostmap::isCurrent() {
  current_ = true;
  for (auto& plugin : plugins_) {
    if (plugin->isEnabled()) current_ = current_ && plugin->isCurrent();
  }
  return current_;
}

void LayeredCostmap::setFootprint(const std::vector<geometry_msgs::Point>& footprint_spec) {
  footprint_ = footprint_spec;
  calculateMinAndMaxDistances(footprint_, inscribed_radius_, circumscribed_radius_);
  for (auto& plugin : plugins_) plugin->onFootprintChanged();
}
}  // namespace carolo_costmap
