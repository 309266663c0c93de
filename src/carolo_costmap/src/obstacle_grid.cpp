#include <carolo_costmap/obstacle_grid.h>

namespace carolo_costmap {
void WorldBounds::touch(double x, double y) const {
  *min_x = std::min(x, *min_x);
  *min_y = std::min(y, *min_y);
  *max_x = std::max(x, *max_x);
  *max_y = std::max(y, *max_y);
}

unsigned int markObservation(Costmap2D& grid, const Observation& obs, double max_obstacle_height,
                             const WorldBounds& bounds) {
  const double range_sq = obs.obstacle_range * obs.obstacle_range;
  unsigned char* cells = grid.getCharMap();
  unsigned int marked = 0;
  for (const auto& p : obs.cloud) {
    if (p.z > max_obstacle_height) continue;
    const double dx = p.x - obs.origin.x;
    const double dy = p.y - obs.origin.y;
    const double dz = p.z - obs.origin.z;
    if (dx * dx + dy * dy + dz * dz >= range_sq) continue;
    unsigned int mx, my;
    if (!grid.worldToMap(p.x, p.y, mx, my)) continue;
    cells[grid.getIndex(mx, my)] = LETHAL_OBSTACLE;
    bounds.touch(p.x, p.y);
    ++marked;
  }
  return marked;
}

void clipRayToGrid(const Costmap2D& grid, double ox, double oy, double& wx, double& wy) {
  // Keep the end a little inside the upper edges: worldToMap rejects x == origin + size exactly.
  const double margin = 1e-3 * grid.getResolution();
  const double min_x = grid.getOriginX();
  const double min_y = grid.getOriginY();
  const double max_x = min_x + grid.getSizeInMetersX() - margin;
  const double max_y = min_y + grid.getSizeInMetersY() - margin;
  const double dx = wx - ox;
  const double dy = wy - oy;
  double t = 1.0;
  if (wx < min_x) t = std::min(t, (min_x - ox) / dx);
  if (wx > max_x) t = std::min(t, (max_x - ox) / dx);
  if (wy < min_y) t = std::min(t, (min_y - oy) / dy);
  if (wy > max_y) t = std::min(t, (max_y - oy) / dy);
  t = std::max(0.0, t);
  wx = std::min(max_x, std::max(min_x, ox + dx * t));
  wy = std::min(max_y, std::max(min_y, oy + dy * t));
}

namespace {
class ClearCell {
 public:
  explicit ClearCell(unsigned char* cells) : cells_(cells) {}
  inline void operator()(unsigned int offset) { cells_[offset] = FREE_SPACE; }

 private:
  unsigned char* cells_;
};

void clearRay(Costmap2D& grid, unsigned int x0, unsigned int y0, double ox, double oy, const ObservationPoint& end,
              bool end_is_hit, double raytrace_range, unsigned int cell_raytrace_range, const WorldBounds& bounds) {
  double wx = end.x;
  double wy = end.y;
  if (!std::isfinite(wx) || !std::isfinite(wy)) return;
  clipRayToGrid(grid, ox, oy, wx, wy);
  const bool clipped = wx != end.x || wy != end.y;
  unsigned int x1, y1;
  if (!grid.worldToMap(wx, wy, x1, y1)) return;
  grid.raytraceLine(ClearCell(grid.getCharMap()), x0, y0, x1, y1, cell_raytrace_range);
  // The end cell holds the obstacle for a hit; a ray cut at the border or without a hit is free
  // up to and including its last cell (within the raytrace range).
  if ((clipped || !end_is_hit) &&
      std::hypot(static_cast<double>(x1) - x0, static_cast<double>(y1) - y0) <= cell_raytrace_range)
    grid.getCharMap()[grid.getIndex(x1, y1)] = FREE_SPACE;
  // The bounds must cover what was cleared: the ray end, or the point raytrace_range along it.
  const double len = std::hypot(wx - ox, wy - oy);
  if (len > raytrace_range && len > 0.0) {
    const double s = raytrace_range / len;
    wx = ox + (wx - ox) * s;
    wy = oy + (wy - oy) * s;
  }
  bounds.touch(wx, wy);
}
}  // namespace

bool raytraceFreespace(Costmap2D& grid, const Observation& obs, const WorldBounds& bounds) {
  const double ox = obs.origin.x;
  const double oy = obs.origin.y;
  unsigned int x0, y0;
  if (!grid.worldToMap(ox, oy, x0, y0)) return false;
  bounds.touch(ox, oy);
  const unsigned int cell_raytrace_range = grid.cellDistance(obs.raytrace_range);
  for (const auto& p : obs.cloud)
    clearRay(grid, x0, y0, ox, oy, p, true, obs.raytrace_range, cell_raytrace_range, bounds);
  for (const auto& p : obs.free_ends)
    clearRay(grid, x0, y0, ox, oy, p, false, obs.raytrace_range, cell_raytrace_range, bounds);
  return true;
}
}  // namespace carolo_costmap
