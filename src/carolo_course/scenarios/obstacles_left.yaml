# Five obstacles on the left lane, on straights and in curves (the thesis's second scenario).
track: default
robot: {s: 0.0, lane: right}
obstacles:
  - {s: 7.0, lane: left, length: 0.4, width: 0.3, height: 0.3}     # long straight
  - {s: 15.0, lane: left, length: 0.4, width: 0.3, height: 0.3}    # wide left curve
  - {s: 26.0, lane: left, length: 0.4, width: 0.3, height: 0.3}    # tight hairpin
  - {s: 36.0, lane: left, length: 0.4, width: 0.3, height: 0.3}    # left curve of the S-bend
  - {s: 49.5, lane: left, length: 0.4, width: 0.3, height: 0.3}    # straight before the last curve
