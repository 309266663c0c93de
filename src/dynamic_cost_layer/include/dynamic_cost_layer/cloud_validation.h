// Checks a point cloud with per-point disc parameters before it reaches the grid (no ROS).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace dynamic_cost_layer {
// Channel names as markfreespace publishes them.
extern const char* const kInflationRadiusChannel;
extern const char* const kMaxCostChannel;
extern const char* const kMinCostChannel;

struct CloudPoint {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

struct NamedChannel {
  std::string name;
  std::vector<float> values;
};

// A disc still in the cloud's frame.
struct SourceDisc {
  CloudPoint centre;
  double radius = 0.0;
  double max_cost = 0.0;
  double min_cost = 0.0;
};

// Rules: a cloud without one of the three channels, or with a channel whose length differs from
// the number of points, is rejected whole (its values cannot be matched to points). A single bad
// point (NaN/inf coordinate, NaN or negative radius, cost outside 0..254, MinCost above a
// non-zero MaxCost) is dropped and the rest of the cloud is used.
struct CloudCheck {
  bool rejected = false;
  std::string rejection;       // why the whole cloud was rejected
  std::string rejection_kind;  // the same without counts, e.g. "no channel MinCost" (for throttling)
  std::vector<SourceDisc> discs;
  size_t bad_coordinates = 0;
  size_t bad_radii = 0;
  size_t bad_costs = 0;
  size_t inverted_costs = 0;
  long first_bad_index = -1;
  size_t droppedPoints() const { return bad_coordinates + bad_radii + bad_costs + inverted_costs; }
  // One line naming each problem and the first bad point, for a throttled warning.
  std::string describeDropped() const;
};

CloudCheck checkCloud(const std::vector<CloudPoint>& points, const std::vector<NamedChannel>& channels);

}  // namespace dynamic_cost_layer
