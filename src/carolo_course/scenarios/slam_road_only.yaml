# The thesis's first SLAM test: the default course with nothing but the road (the lidar sees
# nothing; the map comes from the road markings alone).
description: SLAM test 1, road points only
track: default
robot: {s: 0.0, lane: right}
obstacles: []
roadside: []
