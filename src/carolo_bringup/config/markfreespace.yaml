# markfreespace defaults (thesis table 4.2); all but the frames are changeable with rqt_reconfigure.
MaxCost: 150
MinCost: 20
LeftInflation: 0.5
RightRemoval: 0.4
ObstacleRemoval: 1.2
InflPointDistance: 0.0
ClearPointDistance: 0.5
OffRoadCost: 200.0        # the band right of the right border: passing beyond it costs more than the left lane
OffRoadWidth: 1.0
robot_frame: base_footprint
fixed_frame: odom
max_road_age: 0.5
transform_timeout: 0.1
sample_step: 0.05
