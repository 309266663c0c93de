// Clouds with missing/mismatched channels are rejected; single bad points are dropped.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dynamic_cost_layer/cloud_validation.h"

using dynamic_cost_layer::checkCloud;
using dynamic_cost_layer::CloudPoint;
using dynamic_cost_layer::NamedChannel;

namespace {
const float kNaN = std::numeric_limits<float>::quiet_NaN();

std::vector<NamedChannel> channels(std::vector<float> radius, std::vector<float> max_cost,
                                   std::vector<float> min_cost) {
  // Deliberately out of order and with an unrelated channel: channels are found by name.
  return {{"MinCost", std::move(min_cost)},
          {"intensity", {1, 2, 3}},
          {"InflationRadius", std::move(radius)},
          {"MaxCost", std::move(max_cost)}};
}

const std::vector<CloudPoint> kThree = {{1, 2, 0}, {3, 4, 0}, {5, 6, 0}};
}  // namespace

TEST(CheckCloud, FindsChannelsByName) {
  const auto check = checkCloud(kThree, channels({0.5, 1.0, 0.2}, {150, 0, 90}, {20, 0, 10}));
  ASSERT_FALSE(check.rejected);
  ASSERT_EQ(check.discs.size(), 3u);
  EXPECT_DOUBLE_EQ(check.discs[1].centre.x, 3.0);
  EXPECT_FLOAT_EQ(check.discs[0].radius, 0.5f);
  EXPECT_EQ(check.discs[0].max_cost, 150);
  EXPECT_EQ(check.discs[2].min_cost, 10);
  EXPECT_EQ(check.droppedPoints(), 0u);
}

TEST(CheckCloud, RejectsACloudWithoutAChannelAndNamesIt) {
  std::vector<NamedChannel> without_min = {{"InflationRadius", {1, 1, 1}}, {"MaxCost", {1, 1, 1}}};
  const auto check = checkCloud(kThree, without_min);
  EXPECT_TRUE(check.rejected);
  EXPECT_TRUE(check.discs.empty());
  EXPECT_NE(check.rejection.find("'MinCost'"), std::string::npos) << check.rejection;
  EXPECT_EQ(check.rejection_kind, "no channel MinCost");
  const auto unnamed = checkCloud(kThree, {{"", {1, 1, 1}}, {"MaxCost", {1, 1, 1}}, {"MinCost", {1, 1, 1}}});
  EXPECT_TRUE(unnamed.rejected);
  EXPECT_NE(unnamed.rejection.find("'InflationRadius'"), std::string::npos) << unnamed.rejection;
}

TEST(CheckCloud, RejectsMismatchedChannelLengths) {
  const auto check = checkCloud(kThree, channels({1, 1, 1}, {100, 100}, {1, 1, 1}));
  EXPECT_TRUE(check.rejected);
  EXPECT_NE(check.rejection.find("'MaxCost' has 2 values for 3 points"), std::string::npos) << check.rejection;
}

TEST(CheckCloud, DropsPointsWithNaNCoordinates) {
  std::vector<CloudPoint> points = kThree;
  points[1].y = kNaN;
  points[2].z = std::numeric_limits<double>::infinity();
  const auto check = checkCloud(points, channels({1, 1, 1}, {100, 100, 100}, {1, 1, 1}));
  ASSERT_FALSE(check.rejected);
  ASSERT_EQ(check.discs.size(), 1u);
  EXPECT_EQ(check.bad_coordinates, 2u);
  EXPECT_EQ(check.first_bad_index, 1);
  EXPECT_NE(check.describeDropped().find("NaN/inf coordinate"), std::string::npos);
}

TEST(CheckCloud, DropsNegativeOrNaNRadii) {
  const auto check = checkCloud(kThree, channels({-0.1f, kNaN, 0.0f}, {100, 100, 100}, {1, 1, 1}));
  ASSERT_FALSE(check.rejected);
  ASSERT_EQ(check.discs.size(), 1u);
  EXPECT_DOUBLE_EQ(check.discs[0].centre.x, 5.0);
  EXPECT_EQ(check.bad_radii, 2u);
  EXPECT_NE(check.describeDropped().find("negative InflationRadius"), std::string::npos);
}

TEST(CheckCloud, DropsCostsOutsideTheWritableRangeAndInvertedCosts) {
  const auto check = checkCloud(kThree, channels({1, 1, 1}, {255, 100, 50}, {10, -1, 60}));
  ASSERT_FALSE(check.rejected);
  EXPECT_TRUE(check.discs.empty());
  EXPECT_EQ(check.bad_costs, 2u);
  EXPECT_EQ(check.inverted_costs, 1u);
}

TEST(CheckCloud, ClearingPointsIgnoreTheirMinCost) {
  const auto check = checkCloud(kThree, channels({1, 1, 1}, {0, 0, 0}, {0, 30, 254}));
  ASSERT_EQ(check.discs.size(), 3u);
  for (const auto& disc : check.discs) EXPECT_EQ(disc.min_cost, 0.0);
}

TEST(CheckCloud, AcceptsAnEmptyCloudWithItsChannels) {
  const auto check = checkCloud({}, {{"InflationRadius", {}}, {"MaxCost", {}}, {"MinCost", {}}});
  EXPECT_FALSE(check.rejected);
  EXPECT_TRUE(check.discs.empty());
}
