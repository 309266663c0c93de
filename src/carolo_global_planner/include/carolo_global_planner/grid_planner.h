// A* / Dijkstra over a cost grid with global_planner's cost model and parameter names.
//
// Graph: one node per cell; use_quadratic selects 8 neighbours (diagonal steps of length sqrt 2, a
// closer approximation of Euclidean length, like global_planner's quadratic potential) or 4 neighbours.
// Step cost of a cell: neutral_cost + cost_factor * cost (no cap, so every cost level counts).
// Edge weight between neighbours a and b: 0.5 * (step(a) + step(b)) * step length in cells.
// Cells with cost >= lethal_cost are blocked; unknown cells (255) are traversable with the cost of
// lethal_cost - 1 when allow_unknown, blocked otherwise. The start cell is always traversable (the
// robot stands there). Parents are stored, so a reached goal always yields a path.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "carolo_nav_core/cost_grid.h"

namespace carolo_global_planner {

enum class OrientationMode {
  kNone = 0,                    // identity orientation, goal orientation at the end
  kForward = 1,                 // along the path
  kInterpolate = 2,             // start yaw to goal yaw, linearly over the path
  kForwardThenInterpolate = 3,  // along the path, the last orientation_window_size poses interpolated
  kBackward = 4,
  kLeftward = 5,
  kRightward = 6,
};

// The member initialisers are the documented defaults an unset parameter takes (README.md); the
// deployed values are in carolo_bringup/config/navigation.yaml (GlobalPlanner).
struct PlannerParams {
  bool use_dijkstra = false;
  bool use_quadratic = true;
  bool use_grid_path = true;  // false: straight stretches where they cost no more, then smoothed in free cells
  double neutral_cost = 50.0;
  double cost_factor = 1.0;
  int lethal_cost = 253;
  bool allow_unknown = true;
  double default_tolerance = 0.0;  // metres
  int orientation_mode = 1;
  int orientation_window_size = 1;
  bool outline_map = false;  // true blocks the outermost cells (only sensible on a static map)

  // Throws carolo_params::ParameterError for the first value outside its range; the message names
  // prefix/<parameter>, the value and the allowed range (prefix "" for parameters built in code).
  void check(const std::string& prefix = "") const;
};

struct Pose2D {
  double x = 0, y = 0, yaw = 0;
};

enum class PlanStatus {
  kOk,                 // planned to the requested goal cell
  kOkWithinTolerance,  // goal blocked or unreachable; planned to the closest reachable cell within tolerance
  kStartOutsideMap,
  kGoalOutsideTolerance,  // no reachable cell within default_tolerance of the goal
  kInvalidGrid,
};
const char* toString(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kInvalidGrid;
  std::vector<int> cells;     // cell indices from start to goal
  std::vector<Pose2D> poses;  // world poses (cell centres; the first is the start, the last the goal)
  double cost = 0.0;          // sum of edge weights along cells
  int expanded = 0;           // nodes taken from the queue
  bool ok() const { return status == PlanStatus::kOk || status == PlanStatus::kOkWithinTolerance; }
};

class GridPlanner {
 public:
  explicit GridPlanner(const PlannerParams& params = PlannerParams());
  const PlannerParams& params() const { return params_; }

  PlanResult plan(const carolo_nav_core::CostGridView& grid, const Pose2D& start, const Pose2D& goal);

  // Step cost of entering a cell of this cost value; negative when the cell is blocked.
  double stepCost(uint8_t cost) const;
  // Edge weight of the graph between neighbouring cells a and b (see the file comment); negative if blocked.
  double edgeWeight(const carolo_nav_core::CostGridView& grid, int a, int b) const;

 private:
  // Searches from start_cell to goal_cell (may be -1: exhaust the reachable set). True when reached.
  bool search(const carolo_nav_core::CostGridView& grid, int start_cell, int goal_cell, int& expanded);
  bool traversable(const carolo_nav_core::CostGridView& grid, int cell, int start_cell) const;
  std::vector<int> extract(int start_cell, int goal_cell) const;
  // The cells' path with every stretch replaced by the straight segment between its ends wherever that
  // segment costs no more (sampled every half cell, the same step costs) and crosses no blocked cell;
  // poses about one cell apart. along: the path's cost from its start to each cell.
  std::vector<Pose2D> shortcut(const carolo_nav_core::CostGridView& grid, const std::vector<int>& cells,
                               const std::vector<double>& along) const;
  // Step cost of a cell in the search graph: the start cell as free, negative when blocked.
  double cellStep(const carolo_nav_core::CostGridView& grid, int cell) const;
  // Cost of the straight segment between the centres of cells a and b; negative when it crosses a blocked cell.
  double segmentCost(const carolo_nav_core::CostGridView& grid, int a, int b) const;
  void smooth(const carolo_nav_core::CostGridView& grid, std::vector<Pose2D>& poses) const;
  void orient(std::vector<Pose2D>& poses, const Pose2D& start, const Pose2D& goal) const;

  // Starts a search over n cells: a new generation of marks_, so no per-call pass over the grid.
  void beginSearch(int n);
  bool closed(int cell) const { return marks_[cell] == closed_mark_; }

  struct OpenEntry {
    uint64_t key;  // the bits of f = g + heuristic (>= 0, so they order like f)
    int cell;
    int x, y;  // the cell's coordinates (no division when it is expanded)
  };
  // Radix heap (Ahuja et al.): a monotone priority queue, as A* with a consistent heuristic (and
  // Dijkstra) never takes a key below the last one taken. Bucket b holds keys whose highest bit
  // differing from the last key taken is b - 1; bucket 0 the keys equal to it (taken last in, first out:
  // the deeper node first on ties).
  class RadixHeap {
   public:
    void clear();
    bool empty() const { return size_ == 0; }
    void push(const OpenEntry& e);
    OpenEntry pop();

   private:
    static int bucket(uint64_t key, uint64_t last) { return key == last ? 0 : 64 - __builtin_clzll(key ^ last); }
    std::vector<OpenEntry> buckets_[65];
    uint64_t last_ = 0;
    size_t size_ = 0;
  };

  PlannerParams params_;
  double step_cost_[256];    // stepCost of every cost value (negative: blocked)
  std::vector<double> g_;    // valid where marks_ is the current generation's open or closed mark
  std::vector<int> parent_;  // likewise
  std::vector<uint32_t> marks_;
  uint32_t open_mark_ = 0, closed_mark_ = 1;
  RadixHeap open_;  // lazy deletion: stale entries are skipped when taken
  int start_cell_ = -1;
};

}  // namespace carolo_global_planner
