# markfreespace defaults (thesis table 4.2); all but the frames are changeable with rqt_reconfigure.
MaxCost: 150
MinCost: 20
LeftInflation: 0.5
RightRemoval: 0.4
ObstacleRemoval: 1.2
ObstacleApproach: 1.5      # not in the thesis: the zone reaches 1.5 m further back, a lane change at 1.2 m/s needs ~2.5 m
LineExtension: 1.0         # not in the thesis: in curves the camera sees the lines 1-2 m ahead, the lidar obstacles 3.5 m
InflPointDistance: 0.0
ClearPointDistance: 0.5
OffRoadCost: 200.0        # the band right of the right border: passing beyond it costs more than the left lane
OffRoadWidth: 1.0
robot_frame: base_footprint
fixed_frame: odom
max_road_age: 0.5
transform_timeout: 0.1
sample_step: 0.05
