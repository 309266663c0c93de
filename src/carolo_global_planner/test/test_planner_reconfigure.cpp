// A dynamic_reconfigure request onto the global planner's parameters (planner_reconfigure.h): a good
// request is applied, a bad one refused naming the parameter with the parameters in use kept; and the
// reconfigured neutral_cost changes the plan's cost as the cost model says.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include <carolo_params/check.h>

#include "carolo_global_planner/grid_planner.h"
#include "carolo_global_planner/planner_reconfigure.h"
#include "carolo_global_planner/read_planner_params.h"

using namespace carolo_global_planner;
using carolo_params::ParameterError;

namespace {

const char* const kNs = "/move_base/GlobalPlanner";

// What the plugin's callback does: applied, or refused with the old parameters kept ("" when applied).
std::string reconfigure(PlannerParams& in_use, const ReconfigureValues& request) {
  try {
    in_use = reconfigured(in_use, request, kNs);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

// Names readPlannerParams asks a parameter source for.
struct RecordingParams {
  std::set<std::string>* names;
  template <typename T>
  T read(const std::string& name, const T& default_value) const {
    names->insert(name);
    return default_value;
  }
  std::string prefix() const { return ""; }
};

}  // namespace

TEST(PlannerReconfigure, EveryNameIsAStartUpParameter) {
  std::set<std::string> read_names;
  readPlannerParams(RecordingParams{&read_names});
  for (const std::string& name : reconfigurableParameters()) EXPECT_EQ(read_names.count(name), 1u) << name;
  EXPECT_EQ(reconfigurableParameters().size(), 10u);
}

TEST(PlannerReconfigure, AGoodRequestIsApplied) {
  PlannerParams p;
  EXPECT_EQ(reconfigure(p, {{"neutral_cost", 80.0},
                            {"cost_factor", 2},  // an int for a double
                            {"lethal_cost", 200},
                            {"use_dijkstra", true},
                            {"orientation_mode", 2},
                            {"default_tolerance", 0.5}}),
            "");
  EXPECT_DOUBLE_EQ(p.neutral_cost, 80.0);
  EXPECT_DOUBLE_EQ(p.cost_factor, 2.0);
  EXPECT_EQ(p.lethal_cost, 200);
  EXPECT_TRUE(p.use_dijkstra);
  EXPECT_EQ(p.orientation_mode, 2);
  EXPECT_DOUBLE_EQ(p.default_tolerance, 0.5);
  EXPECT_TRUE(p.use_quadratic);  // untouched
  const PlannerParams q = p;
  EXPECT_EQ(reconfigureValues(reconfigured(q, reconfigureValues(q))), reconfigureValues(q));
}

TEST(PlannerReconfigure, ABadRequestIsRefusedWholeAndTheOldParametersStay) {
  PlannerParams p;
  p.neutral_cost = 66.0;
  const ReconfigureValues old = reconfigureValues(p);
  EXPECT_EQ(reconfigure(p, {{"cost_factor", 3.0}, {"lethal_cost", 300}}),
            "parameter '/move_base/GlobalPlanner/lethal_cost' = 300 is outside [1, 255]");
  EXPECT_NE(reconfigure(p, {{"neutral_cost", 0.0}}).find("'/move_base/GlobalPlanner/neutral_cost' = 0"),
            std::string::npos);
  EXPECT_NE(reconfigure(p, {{"orientation_mode", 7}}).find("orientation_mode"), std::string::npos);
  EXPECT_NE(reconfigure(p, {{"default_tolerance", std::nan("")}}).find("default_tolerance"), std::string::npos);
  EXPECT_EQ(reconfigure(p, {{"outline_map", true}}),
            "parameter '/move_base/GlobalPlanner/outline_map' is not reconfigurable");
  EXPECT_EQ(reconfigure(p, {{"lethal_cost", 2.5}}),
            "parameter '/move_base/GlobalPlanner/lethal_cost' has the wrong type");
  EXPECT_EQ(reconfigureValues(p), old);
}

// The behaviour: on a free straight corridor of n cells the cost is n steps of neutral_cost; a
// reconfigured neutral_cost scales it, a reconfigured cost_factor weighs a costed cell.
TEST(PlannerReconfigure, TheReconfiguredCostsChangeThePlansCost) {
  const int w = 21, h = 1;
  std::vector<uint8_t> cells(w * h, 0);
  cells[10] = 100;  // one costed cell on the way
  const carolo_nav_core::CostGridView grid{w, h, 0.05, 0.0, 0.0, cells.data()};
  const Pose2D start{0.025, 0.025, 0.0}, goal{0.05 * 20 + 0.025, 0.025, 0.0};
  PlannerParams p;
  p.cost_factor = 0.0;
  const double base = GridPlanner(p).plan(grid, start, goal).cost;
  EXPECT_NEAR(base, 20 * p.neutral_cost, 1e-6);
  const PlannerParams doubled = reconfigured(p, {{"neutral_cost", 2 * p.neutral_cost}}, kNs);
  EXPECT_NEAR(GridPlanner(doubled).plan(grid, start, goal).cost, 2 * base, 1e-6);
  const PlannerParams costed = reconfigured(p, {{"cost_factor", 1.0}}, kNs);
  // the costed cell counts half on each of its two edges
  EXPECT_NEAR(GridPlanner(costed).plan(grid, start, goal).cost, base + 100.0, 1e-6);
}
