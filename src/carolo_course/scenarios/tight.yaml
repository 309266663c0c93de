# The tight course with obstacles in curves and right after them (the generator's seed 34, see
# tracks/tight.yaml): s = 10.8 in the first 1.5 m curve, 27.65 right after the 6.75 m curve, 35.8
# right after the second 1.5 m curve, 42.85 in the S-bend's right curve right after the third,
# 48.7 right after the S-bend.
description: radii of 1.5 m, an S-bend without a straight, obstacles in and right after curves
track: tight
robot: {s: 0.0, lane: right}
obstacles:
  - {s: 10.8, lane: right, length: 0.47, width: 0.28, height: 0.28}
  - {s: 27.65, lane: left, length: 0.42, width: 0.28, height: 0.26}
  - {s: 35.8, lane: right, length: 0.48, width: 0.34, height: 0.27}
  - {s: 42.85, lane: right, length: 0.44, width: 0.26, height: 0.22}
  - {s: 48.7, lane: left, length: 0.42, width: 0.29, height: 0.27}
