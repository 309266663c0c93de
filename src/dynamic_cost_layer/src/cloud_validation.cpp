#include "dynamic_cost_layer/cloud_validation.h"

#include <cmath>
#include <sstream>

#include "dynamic_cost_layer/disc_rasterizer.h"

namespace dynamic_cost_layer {
const char* const kInflationRadiusChannel = "InflationRadius";
const char* const kMaxCostChannel = "MaxCost";
const char* const kMinCostChannel = "MinCost";

namespace {
const NamedChannel* findChannel(const std::vector<NamedChannel>& channels, const std::string& name) {
  for (const NamedChannel& channel : channels) {
    if (channel.name == name) return &channel;
  }
  return nullptr;
}

std::string channelList(const std::vector<NamedChannel>& channels) {
  if (channels.empty()) return "none";
  std::string names;
  for (const NamedChannel& channel : channels) names += (names.empty() ? "'" : ", '") + channel.name + "'";
  return names;
}

bool isCost(double value) {
  return std::isfinite(value) && value >= 0.0 && value <= kMaxWritableCost;
}
}  // namespace

std::string CloudCheck::describeDropped() const {
  std::ostringstream out;
  out << "dropped " << droppedPoints() << " point(s), first at index " << first_bad_index << ":";
  if (bad_coordinates > 0) out << " " << bad_coordinates << " with a NaN/inf coordinate;";
  if (bad_radii > 0) out << " " << bad_radii << " with a NaN/inf or negative InflationRadius;";
  if (bad_costs > 0) out << " " << bad_costs << " with MaxCost/MinCost outside 0..254 or NaN;";
  if (inverted_costs > 0) out << " " << inverted_costs << " with MinCost above a non-zero MaxCost;";
  return out.str();
}

CloudCheck checkCloud(const std::vector<CloudPoint>& points, const std::vector<NamedChannel>& channels) {
  CloudCheck check;
  const char* const required[] = {kInflationRadiusChannel, kMaxCostChannel, kMinCostChannel};
  const NamedChannel* found[3] = {nullptr, nullptr, nullptr};
  for (int c = 0; c < 3; ++c) {
    found[c] = findChannel(channels, required[c]);
    if (found[c] == nullptr) {
      check.rejected = true;
      check.rejection_kind = std::string("no channel ") + required[c];
      check.rejection = std::string("cloud has no channel '") + required[c] + "' (channels: " + channelList(channels) +
                        "); cloud dropped";
      return check;
    }
    if (found[c]->values.size() != points.size()) {
      check.rejected = true;
      check.rejection_kind = std::string("length of ") + required[c];
      check.rejection = std::string("channel '") + required[c] + "' has " + std::to_string(found[c]->values.size()) +
                        " values for " + std::to_string(points.size()) + " points; cloud dropped";
      return check;
    }
  }
  check.discs.reserve(points.size());
  for (size_t n = 0; n < points.size(); ++n) {
    const CloudPoint& p = points[n];
    const double radius = found[0]->values[n];
    const double max_cost = found[1]->values[n];
    const double min_cost = found[2]->values[n];
    size_t* problem = nullptr;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      problem = &check.bad_coordinates;
    else if (!std::isfinite(radius) || radius < 0.0)
      problem = &check.bad_radii;
    else if (!isCost(max_cost) || !isCost(min_cost))
      problem = &check.bad_costs;
    else if (max_cost > 0.0 && min_cost > max_cost)
      problem = &check.inverted_costs;
    if (problem != nullptr) {
      ++*problem;
      if (check.first_bad_index < 0) check.first_bad_index = static_cast<long>(n);
      continue;
    }
    check.discs.push_back(SourceDisc{p, radius, max_cost, max_cost == 0.0 ? 0.0 : min_cost});
  }
  return check;
}

}  // namespace dynamic_cost_layer
