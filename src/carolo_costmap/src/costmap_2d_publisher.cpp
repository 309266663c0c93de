#include <carolo_costmap/costmap_2d_publisher.h>

#include <map_msgs/OccupancyGridUpdate.h>

#include <carolo_costmap/box_union.h>

namespace carolo_costmap {
namespace {
std::array<int8_t, 256> makeTranslationTable() {
  std::array<int8_t, 256> table{};
  table[FREE_SPACE] = 0;
  for (int i = 1; i < INSCRIBED_INFLATED_OBSTACLE; ++i) table[i] = static_cast<int8_t>(1 + (97 * (i - 1)) / 251);
  table[INSCRIBED_INFLATED_OBSTACLE] = 99;
  table[LETHAL_OBSTACLE] = 100;
  table[NO_INFORMATION] = -1;
  return table;
}

const std::array<int8_t, 256> kTranslationTable = makeTranslationTable();
}  // namespace

int8_t costToOccupancy(unsigned char cost) {
  return kTranslationTable[cost];
}

void fillOccupancyData(const Costmap2D& costmap, unsigned int x0, unsigned int y0, unsigned int xn, unsigned int yn,
                       std::vector<int8_t>& data) {
  data.resize(static_cast<size_t>(xn - x0) * (yn - y0));
  const unsigned char* cells = costmap.getCharMap();
  size_t i = 0;
  for (unsigned int y = y0; y < yn; ++y) {
    const unsigned char* row = cells + costmap.getIndex(x0, y);
    for (unsigned int x = 0; x < xn - x0; ++x) data[i++] = kTranslationTable[row[x]];
  }
}

Costmap2DPublisher::Costmap2DPublisher(ros::NodeHandle* ros_node, Costmap2D* costmap, std::string global_frame,
                                       std::string topic_name, bool always_send_full_costmap)
    : node_(ros_node),
      costmap_(costmap),
      global_frame_(std::move(global_frame)),
      x0_(0),
      xn_(0),
      y0_(0),
      yn_(0),
      saved_origin_x_(0.0),
      saved_origin_y_(0.0),
      active_(false),
      always_send_full_costmap_(always_send_full_costmap) {
  costmap_pub_ = node_->advertise<nav_msgs::OccupancyGrid>(topic_name, 1, true);
  costmap_update_pub_ = node_->advertise<map_msgs::OccupancyGridUpdate>(topic_name + "_updates", 1);
}

void Costmap2DPublisher::updateBounds(unsigned int x0, unsigned int xn, unsigned int y0, unsigned int yn) {
  if (xn <= x0 || yn <= y0) return;
  // Half-open bounds: nothing is pending while xn_ <= x0_ or yn_ <= y0_.
  uniteBoxes(xn_ <= x0_ || yn_ <= y0_, x0_, y0_, xn_, yn_, x0, y0, xn, yn);
}

void Costmap2DPublisher::prepareGrid() {
  grid_.header.frame_id = global_frame_;
  grid_.header.stamp = ros::Time::now();
  grid_.info.resolution = static_cast<float>(costmap_->getResolution());
  grid_.info.width = costmap_->getSizeInCellsX();
  grid_.info.height = costmap_->getSizeInCellsY();
  grid_.info.origin.position.x = costmap_->getOriginX();
  grid_.info.origin.position.y = costmap_->getOriginY();
  grid_.info.origin.position.z = 0.0;
  grid_.info.origin.orientation.w = 1.0;
  saved_origin_x_ = costmap_->getOriginX();
  saved_origin_y_ = costmap_->getOriginY();
  fillOccupancyData(*costmap_, 0, 0, grid_.info.width, grid_.info.height, grid_.data);
}

void Costmap2DPublisher::publishCostmap() {
  if (costmap_pub_.getNumSubscribers() == 0 && costmap_update_pub_.getNumSubscribers() == 0) {
    // Nobody listens: skip the conversion, and send a full grid to whoever subscribes later.
    active_ = false;
    x0_ = xn_ = y0_ = yn_ = 0;
    return;
  }
  const float resolution = static_cast<float>(costmap_->getResolution());
  if (always_send_full_costmap_ || !active_ || grid_.info.resolution != resolution ||
      grid_.info.width != costmap_->getSizeInCellsX() || grid_.info.height != costmap_->getSizeInCellsY() ||
      saved_origin_x_ != costmap_->getOriginX() || saved_origin_y_ != costmap_->getOriginY()) {
    prepareGrid();
    costmap_pub_.publish(grid_);
  } else if (x0_ < xn_ && y0_ < yn_) {
    map_msgs::OccupancyGridUpdate update;
    update.header.stamp = ros::Time::now();
    update.header.frame_id = global_frame_;
    update.x = x0_;
    update.y = y0_;
    update.width = xn_ - x0_;
    update.height = yn_ - y0_;
    fillOccupancyData(*costmap_, x0_, y0_, xn_, yn_, update.data);
    costmap_update_pub_.publish(update);
  }
  active_ = true;
  x0_ = xn_ = y0_ = yn_ = 0;
}
}  // namespace carolo_costmap
