# PoseFinder parameters (thesis table 4.1; all changeable at run time with dynamic_reconfigure).
CRadThresh: 6.0            # m (0.5-20): a fitted radius above this uses the line approximation
GoalDist: 4.0              # m (0.5-20): keep below half the costmap width (9 m)
GoalAngle: 0.33            # units of pi (0.1-2): the circle goal's arc is capped at this angle
reductionradius: 0.1       # m (0.05-2.5): map cells closer than this merge (markings and roadside objects stay apart)
MapCostThresh: 50          # (0-100): map cells above this are road markings
rate: 10.0                 # Hz: a new goal this often (camera to command: median 65 ms, 2 Hz: 285-355 ms)
prediction_timeout: 3.0    # s: the last fit is used this long without a new one, then the goal is cancelled
max_extrapolation: 0.5     # m: a goal lies at most this far beyond the farthest detected point (along the road)
min_goal_dist: 1.0         # m: the goal never comes closer than this
lane_width: 0.9            # m: used when the detection reports no plausible lane width
min_points: 3              # points a line needs to be fitted
use_map: true              # map goal first when a map is published
map_fov: 2.0944            # rad: field of view of the map goal
map_timeout: 10.0          # s: an older map is ignored
obstacle_goal_margin: 1.2  # m (0-5): a goal this near (before or behind) a lidar point in the right lane goes left
obstacle_timeout: 0.5      # s: older lidar points (scan, remapped to scan_filtered) are ignored
# static (read once)
goal_frame: odom
base_frame: base_footprint
map_frame: map
tf_timeout: 0.1            # s to wait for odom -> base_footprint at a road's stamp
action: move_base
