#include <carolo_costmap/layer.h>
#include <carolo_costmap/layered_costmap.h>

namespace carolo_costmap {
Layer::Layer() : layered_costmap_(nullptr), current_(false), enabled_(false), name_(), tf_(nullptr) {}

void Layer::initialize(LayeredCostmap* parent, std::string name, tf2_ros::Buffer* tf) {
  layered_costmap_ = parent;
  name_ = std::move(name);
  tf_ = tf;
  onInitialize();
}

const std::vector<geometry_msgs::Point>& Layer::getFootprint() const {
  if (layered_costmap_ == nullptr) return footprint_spec_;
  return layered_costmap_->getFootprint();
}
}  // namespace carolo_costmap
