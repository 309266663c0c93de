#include <carolo_costmap/costmap_layer.h>

namespace carolo_costmap {
void CostmapLayer::touch(double x, double y, double* min_x, double* min_y, double* max_x, double* max_y) {
  *min_x = std::min(x, *min_x);
  *min_y = std::min(y, *min_y);
  *max_x = std::max(x, *max_x);
  *max_y = std::max(y, *max_y);
}

void CostmapLayer::matchSize() {
  Costmap2D* master = layered_costmap_->getCostmap();
  resizeMap(master->getSizeInCellsX(), master->getSizeInCellsY(), master->getResolution(), master->getOriginX(),
            master->getOriginY());
}

void CostmapLayer::clearArea(int start_x, int start_y, int end_x, int end_y, bool invert_area) {
  for (int x = 0; x < static_cast<int>(size_x_); ++x) {
    const bool x_in = start_x <= x && x < end_x;
    for (int y = 0; y < static_cast<int>(size_y_); ++y) {
      const bool inside = x_in && start_y <= y && y < end_y;
      if (inside != invert_area) costmap_[getIndex(x, y)] = default_value_;
    }
  }
}

void CostmapLayer::addExtraBounds(double mx0, double my0, double mx1, double my1) {
  extra_min_x_ = std::min(mx0, extra_min_x_);
  extra_max_x_ = std::max(mx1, extra_max_x_);
  extra_min_y_ = std::min(my0, extra_min_y_);
  extra_max_y_ = std::max(my1, extra_max_y_);
  has_extra_bounds_ = true;
}

void CostmapLayer::useExtraBounds(double* min_x, double* min_y, double* max_x, double* max_y) {
  if (!has_extra_bounds_) return;
  *min_x = std::min(extra_min_x_, *min_x);
  *min_y = std::min(extra_min_y_, *min_y);
  *max_x = std::max(extra_max_x_, *max_x);
  *max_y = std::max(extra_max_y_, *max_y);
  extra_min_x_ = 1e6;
  extra_min_y_ = 1e6;
  extra_max_x_ = -1e6;
  extra_max_y_ = -1e6;
  has_extra_bounds_ = false;
}

namespace {
// The layer grid is always matchSize()d to the master, so both share cell indices.
template <class Combine>
void combineWindow(unsigned char* master, const unsigned char* layer, unsigned int size_x, int min_i, int min_j,
                   int max_i, int max_j, Combine combine) {
  for (int j = min_j; j < max_j; ++j) {
    unsigned int it = j * size_x + min_i;
    for (int i = min_i; i < max_i; ++i, ++it) combine(master[it], layer[it]);
  }
}
}  // namespace

void CostmapLayer::updateWithMax(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) {
  if (!enabled_) return;
  combineWindow(master_grid.getCharMap(), costmap_, master_grid.getSizeInCellsX(), min_i, min_j, max_i, max_j,
                [](unsigned char& m, unsigned char c) {
                  if (c == NO_INFORMATION) return;
                  if (m == NO_INFORMATION || m < c) m = c;
                });
}

void CostmapLayer::updateWithTrueOverwrite(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) {
  if (!enabled_) return;
  combineWindow(master_grid.getCharMap(), costmap_, master_grid.getSizeInCellsX(), min_i, min_j, max_i, max_j,
                [](unsigned char& m, unsigned char c) { m = c; });
}

void CostmapLayer::updateWithOverwrite(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) {
  if (!enabled_) return;
  combineWindow(master_grid.getCharMap(), costmap_, master_grid.getSizeInCellsX(), min_i, min_j, max_i, max_j,
                [](unsigned char& m, unsigned char c) {
                  if (c != NO_INFORMATION) m = c;
                });
}

void CostmapLayer::updateWithAddition(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) {
  if (!enabled_) return;
  combineWindow(master_grid.getCharMap(), costmap_, master_grid.getSizeInCellsX(), min_i, min_j, max_i, max_j,
                [](unsigned char& m, unsigned char c) {
                  if (c == NO_INFORMATION) return;
                  if (m == NO_INFORMATION) {
                    m = c;
                    return;
                  }
                  const int sum = static_cast<int>(m) + c;
                  m = static_cast<unsigned char>(std::min(sum, INSCRIBED_INFLATED_OBSTACLE - 1));
                });
}
}  // namespace carolo_costmap
