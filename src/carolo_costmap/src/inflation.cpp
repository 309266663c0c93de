#include <carolo_costmap/inflation.h>

#include <limits>

namespace carolo_costmap {
Inflater::Inflater()
    : resolution_(0.05),
      inflation_radius_(0.0),
      inscribed_radius_(0.0),
      cost_scaling_factor_(10.0),
      inflate_unknown_(false),
      cell_inflation_radius_(0) {}

void Inflater::configure(double resolution, double inflation_radius, double inscribed_radius,
                         double cost_scaling_factor, bool inflate_unknown) {
  resolution_ = resolution;
  inflation_radius_ = inflation_radius;
  inscribed_radius_ = inscribed_radius;
  cost_scaling_factor_ = cost_scaling_factor;
  inflate_unknown_ = inflate_unknown;
  cell_inflation_radius_ = static_cast<unsigned int>(std::max(0.0, std::ceil(inflation_radius / resolution)));
  const unsigned int max_sq = cell_inflation_radius_ * cell_inflation_radius_;
  cost_by_sq_distance_.resize(max_sq + 1);
  for (unsigned int sq = 0; sq <= max_sq; ++sq)
    cost_by_sq_distance_[sq] = computeCost(std::sqrt(static_cast<double>(sq)));
}

unsigned char Inflater::computeCost(double distance_cells) const {
  if (distance_cells == 0.0) return LETHAL_OBSTACLE;
  const double euclidean_distance = distance_cells * resolution_;
  if (euclidean_distance <= inscribed_radius_) return INSCRIBED_INFLATED_OBSTACLE;
  const double factor = std::exp(-1.0 * cost_scaling_factor_ * (euclidean_distance - inscribed_radius_));
  return static_cast<unsigned char>((INSCRIBED_INFLATED_OBSTACLE - 1) * factor);
}

void Inflater::inflate(Costmap2D& master, int min_i, int min_j, int max_i, int max_j) {
  const int size_x = static_cast<int>(master.getSizeInCellsX());
  const int size_y = static_cast<int>(master.getSizeInCellsY());
  min_i = std::max(0, min_i);
  min_j = std::max(0, min_j);
  max_i = std::min(size_x, max_i);
  max_j = std::min(size_y, max_j);
  if (min_i >= max_i || min_j >= max_j || cell_inflation_radius_ == 0) return;

  const int r = static_cast<int>(cell_inflation_radius_);
  // Source window: obstacles up to r cells outside the written window still inflate into it.
  const int sx0 = std::max(0, min_i - r);
  const int sy0 = std::max(0, min_j - r);
  const int sx1 = std::min(size_x, max_i + r);
  const int sy1 = std::min(size_y, max_j + r);
  const int w = sx1 - sx0;
  unsigned char* cells = master.getCharMap();

  // Pass 1, per column of the source window: vertical distance to the nearest lethal cell in that
  // column, only needed on the written rows (stored row-major, row = my - min_j). "far" is beyond
  // the radius, so such cells never matter. Two sweeps over rows keep the memory access sequential.
  const int far = r + 1;
  const int rows = max_j - min_j;
  column_dist_.assign(static_cast<size_t>(w) * rows, far);
  std::vector<int>& last = last_lethal_row_;
  last.assign(w, std::numeric_limits<int>::min() / 2);
  bool any_source = false;
  for (int my = sy0; my < sy1; ++my) {
    const unsigned char* src = cells + my * size_x + sx0;
    for (int x = 0; x < w; ++x) {
      if (src[x] == LETHAL_OBSTACLE) {
        last[x] = my;
        any_source = true;
      }
    }
    if (my >= min_j && my < max_j) {
      int* dist = column_dist_.data() + static_cast<size_t>(my - min_j) * w;
      for (int x = 0; x < w; ++x) dist[x] = std::min(far, my - last[x]);
    }
  }
  if (!any_source) return;
  last.assign(w, std::numeric_limits<int>::max() / 2);
  for (int my = sy1 - 1; my >= min_j; --my) {
    const unsigned char* src = cells + my * size_x + sx0;
    for (int x = 0; x < w; ++x) {
      if (src[x] == LETHAL_OBSTACLE) last[x] = my;
    }
    if (my < max_j) {
      int* dist = column_dist_.data() + static_cast<size_t>(my - min_j) * w;
      for (int x = 0; x < w; ++x) dist[x] = std::min(dist[x], std::min(far, last[x] - my));
    }
  }

  // Pass 2, per written row: squared distance = min over columns x' of (x − x')² + g(x')², the lower
  // envelope of parabolas.
  envelope_site_.resize(w);
  envelope_start_.resize(w + 1);
  const long long max_sq = static_cast<long long>(r) * r;
  for (int my = min_j; my < max_j; ++my) {
    const int* dist = column_dist_.data() + static_cast<size_t>(my - min_j) * w;
    auto g2 = [dist, far](int x) {
      const long long g = dist[x];
      return g >= far ? std::numeric_limits<long long>::max() / 4 : g * g;
    };
    int k = -1;
    for (int q = 0; q < w; ++q) {
      const long long fq = g2(q);
      if (fq >= std::numeric_limits<long long>::max() / 4) continue;
      while (k >= 0) {
        const int p = envelope_site_[k];
        const double s = ((static_cast<double>(fq) + static_cast<double>(q) * q) -
                          (static_cast<double>(g2(p)) + static_cast<double>(p) * p)) /
                         (2.0 * (q - p));
        if (s <= envelope_start_[k]) {
          --k;
          continue;
        }
        ++k;
        envelope_site_[k] = q;
        envelope_start_[k] = s;
        break;
      }
      if (k < 0) {
        k = 0;
        envelope_site_[0] = q;
        envelope_start_[0] = -std::numeric_limits<double>::infinity();
      }
    }
    if (k < 0) continue;
    int seg = 0;
    const int x_begin = min_i - sx0;
    const int x_end = max_i - sx0;
    unsigned char* out = cells + my * size_x + sx0;
    for (int x = x_begin; x < x_end; ++x) {
      while (seg < k && envelope_start_[seg + 1] < x) ++seg;
      const int p = envelope_site_[seg];
      const long long sq = static_cast<long long>(x - p) * (x - p) + g2(p);
      if (sq > max_sq) continue;
      const unsigned char cost = cost_by_sq_distance_[sq];
      unsigned char& old_cost = out[x];
      if (old_cost == NO_INFORMATION) {
        if (inflate_unknown_ ? cost > FREE_SPACE : cost >= INSCRIBED_INFLATED_OBSTACLE) old_cost = cost;
      } else if (cost > old_cost) {
        old_cost = cost;
      }
    }
  }
}
}  // namespace carolo_costmap
