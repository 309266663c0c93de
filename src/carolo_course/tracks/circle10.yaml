# The thesis's odometry test: a circle of 10 m centre-line radius, counter-clockwise, so the
# right lane centre has radius 10.45 m.
name: circle10
lane_width: 0.9
marking_width: 0.05
middle_dash: [0.4, 0.4]
closed: true
segments:
  - arc: {radius: 10.0, angle: 360}
