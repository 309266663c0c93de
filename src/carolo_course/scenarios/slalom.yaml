# A slalom on the default course: five obstacles 3 m apart, alternating between the lanes from the
# right lane, on the long straight and into the wide left curve. The robot passes each right-lane
# obstacle on the left lane and is back in the right lane before the next, which stands on the
# left. Made by course_gen.random_scenario(np.random.default_rng(1), load_track("default"), 5,
# params=ScenarioParams(slalom_spacing=3.0)).
description: slalom, 5 obstacles alternating lanes 3 m apart
track: default
robot: {s: 0.0, lane: right}
obstacles:
  - {s: 8.05, lane: right, length: 0.4, width: 0.35, height: 0.21}    # long straight
  - {s: 11.05, lane: left, length: 0.49, width: 0.28, height: 0.24}   # wide left curve
  - {s: 14.05, lane: right, length: 0.47, width: 0.29, height: 0.25}
  - {s: 17.05, lane: left, length: 0.31, width: 0.33, height: 0.25}
  - {s: 20.05, lane: right, length: 0.37, width: 0.33, height: 0.23}  # straight after the curve
