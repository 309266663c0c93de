# Five obstacles on the right lane, on straights and in curves (the thesis's third scenario).
track: default
robot: {s: 0.0, lane: right}
obstacles:
  - {s: 5.0, lane: right, length: 0.4, width: 0.3, height: 0.3}    # long straight
  - {s: 14.0, lane: right, length: 0.4, width: 0.3, height: 0.3}   # wide left curve
  - {s: 21.5, lane: right, length: 0.4, width: 0.3, height: 0.3}   # straight
  - {s: 31.0, lane: right, length: 0.4, width: 0.3, height: 0.3}   # straight after the hairpin
  - {s: 45.8, lane: right, length: 0.4, width: 0.3, height: 0.3}   # left curve of the S-bend
