# markfreespace defaults (thesis table 4.2); all but the frames are changeable with rqt_reconfigure.
MaxCost: 150
MinCost: 20
LeftInflation: 0.5
RightRemoval: 0.4
ObstacleRemoval: 1.2
InflPointDistance: 0.0
ClearPointDistance: 0.5
robot_frame: base_footprint
fixed_frame: odom
max_road_age: 0.5
transform_timeout: 0.1
sample_step: 0.05
