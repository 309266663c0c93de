#include <carolo_costmap/costmap_2d.h>

#include <cstring>

namespace carolo_costmap {
Costmap2D::Costmap2D(unsigned int cells_size_x, unsigned int cells_size_y, double resolution, double origin_x,
                     double origin_y, unsigned char default_value)
    : size_x_(cells_size_x),
      size_y_(cells_size_y),
      resolution_(resolution),
      origin_x_(origin_x),
      origin_y_(origin_y),
      costmap_(nullptr),
      default_value_(default_value),
      access_(new mutex_t()) {
  initMaps(size_x_, size_y_);
  resetMapsUnlocked();
}

Costmap2D::Costmap2D()
    : size_x_(0),
      size_y_(0),
      resolution_(0.0),
      origin_x_(0.0),
      origin_y_(0.0),
      costmap_(nullptr),
      default_value_(0),
      access_(new mutex_t()) {}

Costmap2D::Costmap2D(const Costmap2D& map) : costmap_(nullptr), access_(new mutex_t()) {
  *this = map;
}

Costmap2D& Costmap2D::operator=(const Costmap2D& map) {
  if (this == &map) return *this;
  std::lock_guard<mutex_t> lock(*access_);
  deleteMaps();
  size_x_ = map.size_x_;
  size_y_ = map.size_y_;
  resolution_ = map.resolution_;
  origin_x_ = map.origin_x_;
  origin_y_ = map.origin_y_;
  default_value_ = map.default_value_;
  initMaps(size_x_, size_y_);
  if (size_x_ * size_y_ > 0) std::memcpy(costmap_, map.costmap_, size_x_ * size_y_ * sizeof(unsigned char));
  return *this;
}

Costmap2D::~Costmap2D() {
  deleteMaps();
  delete access_;
}

void Costmap2D::deleteMaps() {
  delete[] costmap_;
  costmap_ = nullptr;
}

void Costmap2D::initMaps(unsigned int size_x, unsigned int size_y) {
  delete[] costmap_;
  costmap_ = new unsigned char[static_cast<size_t>(size_x) * size_y];
}

void Costmap2D::resetMapsUnlocked() {
  if (costmap_ != nullptr)
    std::memset(costmap_, default_value_, static_cast<size_t>(size_x_) * size_y_ * sizeof(unsigned char));
}

void Costmap2D::resetMaps() {
  std::lock_guard<mutex_t> lock(*access_);
  resetMapsUnlocked();
}

void Costmap2D::resizeMap(unsigned int size_x, unsigned int size_y, double resolution, double origin_x,
                          double origin_y) {
  std::lock_guard<mutex_t> lock(*access_);
  size_x_ = size_x;
  size_y_ = size_y;
  resolution_ = resolution;
  origin_x_ = origin_x;
  origin_y_ = origin_y;
  initMaps(size_x, size_y);
  resetMapsUnlocked();
}

void Costmap2D::resetMap(unsigned int x0, unsigned int y0, unsigned int xn, unsigned int yn) {
  std::lock_guard<mutex_t> lock(*access_);
  xn = std::min(xn, size_x_);
  yn = std::min(yn, size_y_);
  if (x0 >= xn || y0 >= yn) return;
  const unsigned int len = xn - x0;
  for (unsigned int y = y0 * size_x_ + x0; y < yn * size_x_ + x0; y += size_x_)
    std::memset(costmap_ + y, default_value_, len * sizeof(unsigned char));
}

bool Costmap2D::copyCostmapWindow(const Costmap2D& map, double win_origin_x, double win_origin_y, double win_size_x,
                                  double win_size_y) {
  if (this == &map) return false;
  deleteMaps();
  unsigned int lower_left_x, lower_left_y, upper_right_x, upper_right_y;
  if (!map.worldToMap(win_origin_x, win_origin_y, lower_left_x, lower_left_y) ||
      !map.worldToMap(win_origin_x + win_size_x, win_origin_y + win_size_y, upper_right_x, upper_right_y)) {
    return false;
  }
  size_x_ = upper_right_x - lower_left_x;
  size_y_ = upper_right_y - lower_left_y;
  resolution_ = map.resolution_;
  origin_x_ = win_origin_x;
  origin_y_ = win_origin_y;
  initMaps(size_x_, size_y_);
  copyMapRegion(map.costmap_, lower_left_x, lower_left_y, map.size_x_, costmap_, 0, 0, size_x_, size_x_, size_y_);
  return true;
}

unsigned int Costmap2D::cellDistance(double world_dist) const {
  const double cells_dist = std::max(0.0, std::ceil(world_dist / resolution_));
  return static_cast<unsigned int>(cells_dist);
}

unsigned char Costmap2D::getCost(unsigned int mx, unsigned int my) const {
  return costmap_[getIndex(mx, my)];
}

void Costmap2D::setCost(unsigned int mx, unsigned int my, unsigned char cost) {
  costmap_[getIndex(mx, my)] = cost;
}

void Costmap2D::mapToWorld(unsigned int mx, unsigned int my, double& wx, double& wy) const {
  wx = origin_x_ + (mx + 0.5) * resolution_;
  wy = origin_y_ + (my + 0.5) * resolution_;
}

bool Costmap2D::worldToMap(double wx, double wy, unsigned int& mx, unsigned int& my) const {
  // Written as negated comparisons so that NaN coordinates are rejected as well.
  if (!(wx >= origin_x_) || !(wy >= origin_y_)) return false;
  const double fx = (wx - origin_x_) / resolution_;
  const double fy = (wy - origin_y_) / resolution_;
  if (!(fx < size_x_) || !(fy < size_y_)) return false;
  mx = static_cast<unsigned int>(fx);
  my = static_cast<unsigned int>(fy);
  return mx < size_x_ && my < size_y_;
}

void Costmap2D::worldToMapNoBounds(double wx, double wy, int& mx, int& my) const {
  mx = static_cast<int>(std::floor((wx - origin_x_) / resolution_));
  my = static_cast<int>(std::floor((wy - origin_y_) / resolution_));
}

void Costmap2D::worldToMapEnforceBounds(double wx, double wy, int& mx, int& my) const {
  const double fx = (wx - origin_x_) / resolution_;
  const double fy = (wy - origin_y_) / resolution_;
  // Clamp in floating point first: huge bounds (1e30 sentinels) must not overflow the int cast.
  mx = fx < 0.0 ? 0 : (fx >= size_x_ ? static_cast<int>(size_x_) - 1 : static_cast<int>(fx));
  my = fy < 0.0 ? 0 : (fy >= size_y_ ? static_cast<int>(size_y_) - 1 : static_cast<int>(fy));
}

void Costmap2D::updateOrigin(double new_origin_x, double new_origin_y) {
  // Only whole-cell moves keep the world anchoring of every cell, so snap the requested origin.
  const int cell_ox = static_cast<int>(std::floor((new_origin_x - origin_x_) / resolution_ + 1e-9));
  const int cell_oy = static_cast<int>(std::floor((new_origin_y - origin_y_) / resolution_ + 1e-9));
  if (cell_ox == 0 && cell_oy == 0) return;

  const double new_grid_ox = origin_x_ + cell_ox * resolution_;
  const double new_grid_oy = origin_y_ + cell_oy * resolution_;

  const int size_x = static_cast<int>(size_x_);
  const int size_y = static_cast<int>(size_y_);
  const int lower_left_x = std::min(std::max(cell_ox, 0), size_x);
  const int lower_left_y = std::min(std::max(cell_oy, 0), size_y);
  const int upper_right_x = std::min(std::max(cell_ox + size_x, 0), size_x);
  const int upper_right_y = std::min(std::max(cell_oy + size_y, 0), size_y);
  const unsigned int cell_size_x = upper_right_x - lower_left_x;
  const unsigned int cell_size_y = upper_right_y - lower_left_y;

  std::lock_guard<mutex_t> lock(*access_);
  std::vector<unsigned char> kept(static_cast<size_t>(cell_size_x) * cell_size_y);
  if (!kept.empty())
    copyMapRegion(costmap_, lower_left_x, lower_left_y, size_x_, kept.data(), 0, 0, cell_size_x, cell_size_x,
                  cell_size_y);
  resetMapsUnlocked();
  origin_x_ = new_grid_ox;
  origin_y_ = new_grid_oy;
  if (!kept.empty())
    copyMapRegion(kept.data(), 0, 0, cell_size_x, costmap_, lower_left_x - cell_ox, lower_left_y - cell_oy, size_x_,
                  cell_size_x, cell_size_y);
}

bool Costmap2D::setConvexPolygonCost(const std::vector<geometry_msgs::Point>& polygon, unsigned char cost_value) {
  std::vector<MapLocation> map_polygon;
  for (const auto& p : polygon) {
    MapLocation loc;
    if (!worldToMap(p.x, p.y, loc.x, loc.y)) return false;
    map_polygon.push_back(loc);
  }
  std::vector<MapLocation> polygon_cells;
  convexFillCells(map_polygon, polygon_cells);
  for (const auto& c : polygon_cells) costmap_[getIndex(c.x, c.y)] = cost_value;
  return true;
}

void Costmap2D::polygonOutlineCells(const std::vector<MapLocation>& polygon, std::vector<MapLocation>& polygon_cells) {
  PolygonOutlineCells cell_gatherer(*this, costmap_, polygon_cells);
  // Vertices explicitly, so that a polygon within one cell still covers that cell.
  for (const auto& v : polygon) polygon_cells.push_back(v);
  for (size_t i = 0; i + 1 < polygon.size(); ++i)
    raytraceLine(cell_gatherer, polygon[i].x, polygon[i].y, polygon[i + 1].x, polygon[i + 1].y);
  if (!polygon.empty()) {
    const size_t last = polygon.size() - 1;
    raytraceLine(cell_gatherer, polygon[last].x, polygon[last].y, polygon[0].x, polygon[0].y);
  }
}

void Costmap2D::convexFillCells(const std::vector<MapLocation>& polygon, std::vector<MapLocation>& polygon_cells) {
  if (polygon.size() < 3) return;
  // The outline (raytraceLine excludes each edge's end, which is the next edge's start, so the ring is closed),
  // then every column filled between its lowest and highest outline cell.
  polygonOutlineCells(polygon, polygon_cells);
  if (polygon_cells.empty()) return;
  unsigned int min_x = polygon_cells[0].x, max_x = polygon_cells[0].x;
  for (const auto& c : polygon_cells) {
    min_x = std::min(min_x, c.x);
    max_x = std::max(max_x, c.x);
  }
  std::vector<unsigned int> col_min(max_x - min_x + 1, UINT_MAX), col_max(max_x - min_x + 1, 0);
  for (const auto& c : polygon_cells) {
    col_min[c.x - min_x] = std::min(col_min[c.x - min_x], c.y);
    col_max[c.x - min_x] = std::max(col_max[c.x - min_x], c.y);
  }
  polygon_cells.clear();
  for (unsigned int x = min_x; x <= max_x; ++x) {
    if (col_min[x - min_x] == UINT_MAX) continue;
    for (unsigned int y = col_min[x - min_x]; y <= col_max[x - min_x]; ++y) polygon_cells.push_back(MapLocation{x, y});
  }
}
}  // namespace carolo_costmap
