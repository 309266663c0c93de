#include "carolo_slam/submap_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace carolo_slam {

namespace {
// Cells added around the needed area when the grid grows, so that it does not reallocate every scan.
constexpr int kGrowthMargin = 40;
}  // namespace

SubmapGrid::SubmapGrid(double resolution, double likelihood_sigma) : sigma_(likelihood_sigma) {
  likelihood_.resolution = resolution;
  kernel_radius_ = std::max(1, static_cast<int>(std::ceil(3.0 * sigma_ / resolution)));
  const int size = 2 * kernel_radius_ + 1;
  kernel_.resize(static_cast<size_t>(size) * size);
  for (int dy = -kernel_radius_; dy <= kernel_radius_; ++dy) {
    for (int dx = -kernel_radius_; dx <= kernel_radius_; ++dx) {
      const double d2 = (dx * dx + dy * dy) * resolution * resolution;
      kernel_[static_cast<size_t>(dy + kernel_radius_) * size + dx + kernel_radius_] =
          static_cast<float>(std::exp(-0.5 * d2 / (sigma_ * sigma_)));
    }
  }
}

void SubmapGrid::growToInclude(int min_kx, int min_ky, int max_kx, int max_ky) {
  const int old_max_kx = min_kx_ + likelihood_.width - 1, old_max_ky = min_ky_ + likelihood_.height - 1;
  const bool empty = likelihood_.width == 0;
  if (!empty && min_kx >= min_kx_ && min_ky >= min_ky_ && max_kx <= old_max_kx && max_ky <= old_max_ky) return;
  const int new_min_kx = empty ? min_kx - kGrowthMargin : std::min(min_kx_, min_kx - kGrowthMargin);
  const int new_min_ky = empty ? min_ky - kGrowthMargin : std::min(min_ky_, min_ky - kGrowthMargin);
  const int new_max_kx = empty ? max_kx + kGrowthMargin : std::max(old_max_kx, max_kx + kGrowthMargin);
  const int new_max_ky = empty ? max_ky + kGrowthMargin : std::max(old_max_ky, max_ky + kGrowthMargin);
  const int new_width = new_max_kx - new_min_kx + 1, new_height = new_max_ky - new_min_ky + 1;
  std::vector<float> values(static_cast<size_t>(new_width) * new_height, 0.0f);
  std::vector<uint16_t> hits(values.size(), 0);
  std::vector<uint8_t> observed(values.size(), 0);
  std::vector<uint8_t> marking_observed(values.size(), 0);
  for (int iy = 0; iy < likelihood_.height; ++iy) {
    const size_t src = static_cast<size_t>(iy) * likelihood_.width;
    const size_t dst = static_cast<size_t>(iy + min_ky_ - new_min_ky) * new_width + (min_kx_ - new_min_kx);
    std::copy_n(likelihood_.values.begin() + src, likelihood_.width, values.begin() + dst);
    std::copy_n(hits_.begin() + src, likelihood_.width, hits.begin() + dst);
    std::copy_n(observed_.values.begin() + src, likelihood_.width, observed.begin() + dst);
    std::copy_n(marking_observed_.values.begin() + src, likelihood_.width, marking_observed.begin() + dst);
  }
  observed_.values.swap(observed);
  marking_observed_.values.swap(marking_observed);
  likelihood_.values.swap(values);
  hits_.swap(hits);
  min_kx_ = new_min_kx;
  min_ky_ = new_min_ky;
  likelihood_.width = new_width;
  likelihood_.height = new_height;
  likelihood_.origin = likelihood_.resolution * Eigen::Vector2d(min_kx_, min_ky_);
  observed_.resolution = likelihood_.resolution;
  observed_.origin = likelihood_.origin;
  observed_.width = new_width;
  observed_.height = new_height;
  marking_observed_.resolution = observed_.resolution;
  marking_observed_.origin = observed_.origin;
  marking_observed_.width = new_width;
  marking_observed_.height = new_height;
}

void SubmapGrid::stamp(int kx, int ky, int hit_increment) {
  const int size = 2 * kernel_radius_ + 1;
  const int cx = kx - min_kx_, cy = ky - min_ky_;
  const size_t center = static_cast<size_t>(cy) * likelihood_.width + cx;
  hits_[center] =
      static_cast<uint16_t>(std::min<int>(std::numeric_limits<uint16_t>::max(), hits_[center] + hit_increment));
  for (int dy = -kernel_radius_; dy <= kernel_radius_; ++dy) {
    float* row = &likelihood_.values[static_cast<size_t>(cy + dy) * likelihood_.width + cx];
    const float* kernel_row = &kernel_[static_cast<size_t>(dy + kernel_radius_) * size + kernel_radius_];
    for (int dx = -kernel_radius_; dx <= kernel_radius_; ++dx) row[dx] = std::max(row[dx], kernel_row[dx]);
  }
}

void SubmapGrid::insert(const std::vector<Eigen::Vector2d>& obstacles, const Eigen::Vector2d& sensor_origin,
                        const std::vector<Eigen::Vector2d>& markings) {
  std::vector<Eigen::Vector2d> points = obstacles;
  points.insert(points.end(), markings.begin(), markings.end());
  if (points.empty()) return;
  const double res = likelihood_.resolution;
  int min_kx = std::numeric_limits<int>::max(), min_ky = min_kx;
  int max_kx = std::numeric_limits<int>::min(), max_ky = max_kx;
  std::vector<Eigen::Vector2i> cells;
  cells.reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector2i k(static_cast<int>(std::lround(p.x() / res)), static_cast<int>(std::lround(p.y() / res)));
    cells.push_back(k);
    min_kx = std::min(min_kx, k.x());
    min_ky = std::min(min_ky, k.y());
    max_kx = std::max(max_kx, k.x());
    max_ky = std::max(max_ky, k.y());
  }
  const int origin_kx = static_cast<int>(std::lround(sensor_origin.x() / res));
  const int origin_ky = static_cast<int>(std::lround(sensor_origin.y() / res));
  min_kx = std::min(min_kx, origin_kx);
  min_ky = std::min(min_ky, origin_ky);
  max_kx = std::max(max_kx, origin_kx);
  max_ky = std::max(max_ky, origin_ky);
  growToInclude(min_kx - kernel_radius_, min_ky - kernel_radius_, max_kx + kernel_radius_, max_ky + kernel_radius_);
  for (const auto& k : cells) stamp(k.x(), k.y(), 1);
  markObserved(points, sensor_origin, &observed_);
  if (!markings.empty()) markObserved(markings, sensor_origin, &marking_observed_);
}

void SubmapGrid::markObserved(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& origin,
                              MaskGrid* mask) {
  // Farthest point per sector; the sector is then filled by arcs one cell apart (a few thousand cells).
  constexpr int kSectors = 180;
  const double sector_width = 2.0 * M_PI / kSectors;
  std::vector<double> farthest(kSectors, 0.0);
  for (const auto& p : points) {
    const Eigen::Vector2d d = p - origin;
    const int sector = std::min(kSectors - 1, static_cast<int>((std::atan2(d.y(), d.x()) + M_PI) / sector_width));
    farthest[sector] = std::max(farthest[sector], d.norm());
  }
  // Sub-rays per sector, enough to be a cell apart at the farthest point; their directions are tabulated
  // so the fill needs no trigonometry.
  const double res = likelihood_.resolution;
  const double max_range = *std::max_element(farthest.begin(), farthest.end());
  const int rays = 1 + static_cast<int>(std::ceil(max_range * sector_width / res));
  std::vector<Eigen::Vector2d> directions(static_cast<size_t>(rays) + 1);
  for (int sector = 0; sector < kSectors; ++sector) {
    if (farthest[sector] <= 0.0) continue;
    const double start_angle = -M_PI + sector * sector_width;
    for (int i = 0; i <= rays; ++i) {
      const double angle = start_angle + sector_width * i / rays;
      directions[i] = Eigen::Vector2d(std::cos(angle), std::sin(angle));
    }
    for (double r = 0.0; r <= farthest[sector]; r += res) {
      for (const auto& direction : directions) {
        const Eigen::Vector2d q = origin + r * direction;
        const int ix = static_cast<int>(std::lround(q.x() / res)) - min_kx_;
        const int iy = static_cast<int>(std::lround(q.y() / res)) - min_ky_;
        if (ix < 0 || iy < 0 || ix >= width() || iy >= height()) continue;
        mask->values[static_cast<size_t>(iy) * width() + ix] = 1;
      }
    }
  }
}

void SubmapGrid::markAllObserved() {
  std::fill(observed_.values.begin(), observed_.values.end(), 1);
  std::fill(marking_observed_.values.begin(), marking_observed_.values.end(), 1);
}

void SubmapGrid::insertHits(const Eigen::Vector2d& point, int hit_count) {
  const double res = likelihood_.resolution;
  const int kx = static_cast<int>(std::lround(point.x() / res)), ky = static_cast<int>(std::lround(point.y() / res));
  growToInclude(kx - kernel_radius_, ky - kernel_radius_, kx + kernel_radius_, ky + kernel_radius_);
  stamp(kx, ky, hit_count);
}

void SubmapGrid::buildCoarse(int pool_factor) {
  // Each coarse cell holds the maximum of the fine cells within pool_factor of its centre, so a coarse score
  // is never below the fine score of a pose within half a coarse step (the search does not miss a peak).
  coarse_.resolution = likelihood_.resolution * pool_factor;
  coarse_.origin = likelihood_.origin;
  coarse_.width = (likelihood_.width + pool_factor - 1) / pool_factor;
  coarse_.height = (likelihood_.height + pool_factor - 1) / pool_factor;
  coarse_.values.assign(static_cast<size_t>(coarse_.width) * coarse_.height, 0.0f);
  coarse_observed_.resolution = coarse_.resolution;
  coarse_observed_.origin = coarse_.origin;
  coarse_observed_.width = coarse_.width;
  coarse_observed_.height = coarse_.height;
  coarse_observed_.values.assign(coarse_.values.size(), 0);
  for (int cy = 0; cy < coarse_.height; ++cy) {
    for (int cx = 0; cx < coarse_.width; ++cx) {
      float best = 0.0f;
      uint8_t seen = 0;
      const int fy0 = std::max(0, cy * pool_factor - pool_factor),
                fy1 = std::min(height(), cy * pool_factor + pool_factor + 1);
      const int fx0 = std::max(0, cx * pool_factor - pool_factor),
                fx1 = std::min(width(), cx * pool_factor + pool_factor + 1);
      for (int fy = fy0; fy < fy1; ++fy) {
        const float* row = &likelihood_.values[static_cast<size_t>(fy) * width()];
        const uint8_t* seen_row = &observed_.values[static_cast<size_t>(fy) * width()];
        for (int fx = fx0; fx < fx1; ++fx) {
          best = std::max(best, row[fx]);
          seen |= seen_row[fx];
        }
      }
      coarse_.values[static_cast<size_t>(cy) * coarse_.width + cx] = best;
      coarse_observed_.values[static_cast<size_t>(cy) * coarse_.width + cx] = seen;
    }
  }
}

size_t SubmapGrid::memoryBytes() const {
  return likelihood_.values.size() * sizeof(float) + coarse_.values.size() * sizeof(float) +
         hits_.size() * sizeof(uint16_t) + observed_.values.size() + marking_observed_.values.size() +
         coarse_observed_.values.size();
}

}  // namespace carolo_slam
