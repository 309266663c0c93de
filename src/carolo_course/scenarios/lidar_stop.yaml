# obstacles_right with the lidar stopping for good at t = 12 s, before the second obstacle is in range
track: default
robot: {s: 0.0, lane: right}
obstacles:
  - {s: 5.0, lane: right, length: 0.4, width: 0.3, height: 0.3}
  - {s: 14.0, lane: right, length: 0.4, width: 0.3, height: 0.3}
  - {s: 21.5, lane: right, length: 0.4, width: 0.3, height: 0.3}
  - {s: 31.0, lane: right, length: 0.4, width: 0.3, height: 0.3}
  - {s: 45.8, lane: right, length: 0.4, width: 0.3, height: 0.3}
faults:
  - {sensor: lidar, start: 12.0}
