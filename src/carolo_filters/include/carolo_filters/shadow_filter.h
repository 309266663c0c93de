// Removal of mixed-pixel "veil" points from a laser scan (no ROS), with the semantics of
// laser_filters' ScanShadowsFilter.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace carolo_filters {
struct ShadowFilterParams {
  double min_angle = 10.0;                 // [deg], 0..90: a neighbour seen at less than this angle is a shadow
  double max_angle = 170.0;                // [deg], 90..180: ... or at more than this angle
  int neighbors = 20;                      // beams on each side of a shadow point that are removed if farther
  int window = 1;                          // beams on each side compared with each point
  bool remove_shadow_start_point = false;  // also remove the point the shadow starts at
};

/** The closed interval a parameter must lie in. */
template <typename T>
struct ParamRange {
  T low;
  T high;
};
// Outside these the angle rule is meaningless (min_angle above 90 deg or max_angle below 90 deg would
// call every point a shadow) or the loops would run over more beams than a scan has.
constexpr ParamRange<double> kMinAngleRange{0.0, 90.0};
constexpr ParamRange<double> kMaxAngleRange{90.0, 180.0};
constexpr ParamRange<int> kNeighborsRange{0, 1000};
constexpr ParamRange<int> kWindowRange{0, 1000};

/** Throws std::invalid_argument naming the first parameter outside its range (NaN never passes). */
void validateParams(const ShadowFilterParams& params);

/**
 * For each beam i and each neighbour j within `window` beams, the angle at point i between the
 * outgoing ray through i and the line from j to i is computed (law of cosines, as laser_filters'
 * getAngleWithViewpoint). If it is below min_angle or above max_angle, the line i-j is almost
 * parallel to the beam: i starts a shadow, and every beam within `neighbors` of i that is farther
 * than i is removed (set to NaN). Beams without a valid return (NaN, +-inf, outside
 * [range_min, range_max]) are never removed and pass through unchanged; as comparison partners a
 * no-return beam (+inf or beyond range_max) counts as a surface at range_max (laser_filters'
 * arithmetic turns inf into NaN comparisons and so keeps veil points isolated among no-return
 * beams), NaN and too-short beams are skipped.
 */
class ShadowFilter {
 public:
  /** Throws std::invalid_argument if a parameter is outside its range (validateParams). */
  explicit ShadowFilter(const ShadowFilterParams& params);

  const ShadowFilterParams& params() const { return params_; }

  // Filters `ranges` in place; returns the number of beams set to NaN.
  size_t apply(std::vector<float>& ranges, double angle_increment, double range_min, double range_max);

  // The mask of the last apply(): true where a beam was removed.
  const std::vector<unsigned char>& removed() const { return removed_; }

 private:
  void prepare(double angle_increment);

  ShadowFilterParams params_;
  double min_angle_tan_;
  double max_angle_tan_;  // of (180 deg - max_angle)
  double prepared_increment_;
  std::vector<double> sin_table_;
  std::vector<double> cos_table_;
  std::vector<float> input_;
  std::vector<unsigned char> valid_;
  std::vector<double> partner_;  // range used when a beam is the compared neighbour
  std::vector<unsigned char> removed_;
};

}  // namespace carolo_filters
