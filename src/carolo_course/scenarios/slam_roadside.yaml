# The thesis's second SLAM test: the default course with roadside objects for the lidar on both
# sides, every 1.5 m alternately right and left (boxes, posts and 1.5 m walls at 0.3-0.8 m from the
# outer marking). The third test (30 laps) is this scenario run with
# `rosrun carolo_eval run_scenario slam_roadside --laps 30`; laps are the runner's, not the scenario's.
description: SLAM test 2 (and 3 with --laps 30), road and lidar with roadside objects
track: default
robot: {s: 0.0, lane: right}
obstacles: []
roadside:
  - {s: 1.5, side: right, distance: 0.3, kind: box}
  - {s: 3.0, side: left, distance: 0.5, kind: post}
  - {s: 4.5, side: right, distance: 0.8, kind: wall, length: 1.5}
  - {s: 6.0, side: left, distance: 0.4, kind: post}
  - {s: 7.5, side: right, distance: 0.3, kind: box, length: 0.3, width: 0.3, height: 0.5}
  - {s: 9.0, side: left, distance: 0.5, kind: box}
  - {s: 10.5, side: right, distance: 0.8, kind: post}
  - {s: 12.0, side: left, distance: 0.4, kind: wall, length: 1.5}
  - {s: 13.5, side: right, distance: 0.3, kind: post}
  - {s: 15.0, side: left, distance: 0.5, kind: box, length: 0.3, width: 0.3, height: 0.5}
  - {s: 16.5, side: right, distance: 0.8, kind: box}
  - {s: 18.0, side: left, distance: 0.4, kind: post}
  - {s: 19.5, side: right, distance: 0.3, kind: wall, length: 1.5}
  - {s: 21.0, side: left, distance: 0.5, kind: post}
  - {s: 22.5, side: right, distance: 0.8, kind: box, length: 0.3, width: 0.3, height: 0.5}
  - {s: 24.0, side: left, distance: 0.4, kind: box}
  - {s: 25.5, side: right, distance: 0.3, kind: post}
  - {s: 27.0, side: left, distance: 0.5, kind: wall, length: 1.5}
  - {s: 28.5, side: right, distance: 0.8, kind: post}
  - {s: 30.0, side: left, distance: 0.4, kind: box, length: 0.3, width: 0.3, height: 0.5}
  - {s: 31.5, side: right, distance: 0.3, kind: box}
  - {s: 33.0, side: left, distance: 0.5, kind: post}
  - {s: 34.5, side: right, distance: 0.8, kind: wall, length: 1.5}
  - {s: 36.0, side: left, distance: 0.4, kind: post}
  - {s: 37.5, side: right, distance: 0.3, kind: box, length: 0.3, width: 0.3, height: 0.5}
  - {s: 39.0, side: left, distance: 0.5, kind: box}
  - {s: 40.5, side: right, distance: 0.8, kind: post}
  - {s: 42.0, side: left, distance: 0.4, kind: wall, length: 1.5}
  - {s: 43.5, side: right, distance: 0.3, kind: post}
  - {s: 45.0, side: left, distance: 0.5, kind: box, length: 0.3, width: 0.3, height: 0.5}
  - {s: 46.5, side: right, distance: 0.8, kind: box}
  - {s: 48.0, side: left, distance: 0.4, kind: post}
  - {s: 49.5, side: right, distance: 0.3, kind: wall, length: 1.5}
  - {s: 51.0, side: left, distance: 0.5, kind: post}
  - {s: 52.5, side: right, distance: 0.8, kind: box, length: 0.3, width: 0.3, height: 0.5}
  - {s: 54.0, side: left, distance: 0.4, kind: box}
