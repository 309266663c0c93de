# The thesis's odometry scale test on the 10 m circle.
track: circle10
robot: {s: 0.0, lane: right}
obstacles: []
