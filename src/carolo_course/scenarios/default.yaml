# The thesis's first scenario: the default course without obstacles.
track: default
robot: {s: 0.0, lane: right}
obstacles: []
