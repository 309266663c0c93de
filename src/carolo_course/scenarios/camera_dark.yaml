# obstacles_right with the camera going dark (black frames) for 2 s while the robot passes the third obstacle
track: default
robot: {s: 0.0, lane: right}
obstacles:
  - {s: 5.0, lane: right, length: 0.4, width: 0.3, height: 0.3}
  - {s: 14.0, lane: right, length: 0.4, width: 0.3, height: 0.3}
  - {s: 21.5, lane: right, length: 0.4, width: 0.3, height: 0.3}
  - {s: 31.0, lane: right, length: 0.4, width: 0.3, height: 0.3}
  - {s: 45.8, lane: right, length: 0.4, width: 0.3, height: 0.3}
faults:
  - {sensor: camera, start: 30.0, duration: 2.0}
