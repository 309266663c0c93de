#include "carolo_filters/shadow_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace carolo_filters {
namespace {
constexpr double kPi = 3.14159265358979323846;

double degToRad(double deg) {
  return deg * kPi / 180.0;
}

// tan of an angle in [0, 90] degrees; 90 gives +inf so that "any positive cosine" passes.
double tanOrInfinity(double deg) {
  return deg >= 90.0 ? std::numeric_limits<double>::infinity() : std::tan(degToRad(deg));
}

template <typename T>
void checkInRange(T value, const ParamRange<T>& range, const char* name) {
  if (value >= range.low && value <= range.high) return;
  std::ostringstream out;
  out << "shadow filter parameter " << name << " = " << value << " is outside [" << range.low << ", " << range.high
      << "]";
  throw std::invalid_argument(out.str());
}
}  // namespace

void validateParams(const ShadowFilterParams& params) {
  checkInRange(params.min_angle, kMinAngleRange, "min_angle");
  checkInRange(params.max_angle, kMaxAngleRange, "max_angle");
  checkInRange(params.neighbors, kNeighborsRange, "neighbors");
  checkInRange(params.window, kWindowRange, "window");
}

ShadowFilter::ShadowFilter(const ShadowFilterParams& params)
    : params_(params), prepared_increment_(std::numeric_limits<double>::quiet_NaN()) {
  validateParams(params_);
  min_angle_tan_ = tanOrInfinity(params_.min_angle);
  max_angle_tan_ = tanOrInfinity(180.0 - params_.max_angle);
}

void ShadowFilter::prepare(double angle_increment) {
  if (angle_increment == prepared_increment_) return;
  const int w = params_.window;
  sin_table_.assign(2 * w + 1, 0.0);
  cos_table_.assign(2 * w + 1, 0.0);
  for (int y = -w; y <= w; ++y) {
    // |sin| suffices: the angle's sign does not matter, only its magnitude.
    sin_table_[y + w] = std::fabs(std::sin(y * angle_increment));
    cos_table_[y + w] = std::cos(y * angle_increment);
  }
  prepared_increment_ = angle_increment;
}

size_t ShadowFilter::apply(std::vector<float>& ranges, double angle_increment, double range_min, double range_max) {
  const int n = static_cast<int>(ranges.size());
  removed_.assign(ranges.size(), 0);
  if (n == 0 || !std::isfinite(angle_increment)) return 0;
  prepare(angle_increment);
  input_.assign(ranges.begin(), ranges.end());
  valid_.resize(ranges.size());
  partner_.resize(ranges.size());
  for (int i = 0; i < n; ++i) {
    const float r = input_[i];
    valid_[i] = std::isfinite(r) && r >= range_min && r <= range_max;
    // No return (+inf or beyond range_max) means nothing was seen up to range_max: as a comparison
    // partner it stands for a surface at range_max, so a veil point isolated in no-return space
    // (its neighbours all beyond range) is still recognised. NaN and too-short returns are unknown.
    const bool no_return = r > range_max;  // false for NaN
    partner_[i] = valid_[i] ? r : (no_return ? range_max : std::numeric_limits<double>::quiet_NaN());
  }
  const int w = params_.window;
  const int nb = params_.neighbors;
  for (int i = 0; i < n; ++i) {
    if (!valid_[i]) continue;
    const double r1 = input_[i];
    bool shadow = false;
    for (int y = -w; y <= w && !shadow; ++y) {
      const int j = i + y;
      if (y == 0 || j < 0 || j >= n || std::isnan(partner_[j])) continue;
      const double r2 = partner_[j];
      // The angle at i is atan2(|perpendicular|, along); compare tangents instead of calling atan2.
      const double perpendicular = r2 * sin_table_[y + w];
      const double along = r1 - r2 * cos_table_[y + w];
      if (along > 0.0)
        shadow = perpendicular < along * min_angle_tan_;
      else if (along < 0.0)
        shadow = perpendicular < -along * max_angle_tan_;
    }
    if (!shadow) continue;
    const int k0 = std::max(i - nb, 0);
    const int k1 = std::min(i + nb, n - 1);
    for (int k = k0; k <= k1; ++k) {
      if (valid_[k] && input_[k] > r1) removed_[k] = 1;
    }
    if (params_.remove_shadow_start_point) removed_[i] = 1;
  }
  size_t count = 0;
  for (int i = 0; i < n; ++i) {
    if (removed_[i]) {
      ranges[i] = std::numeric_limits<float>::quiet_NaN();
      ++count;
    }
  }
  return count;
}

}  // namespace carolo_filters
