# road_detection parameters (defaults of the code; the ranges are checked at start-up).
# Frames and odometry
base_frame: base_footprint
odom_frame: odom
odom_topic: ""              # empty: odometry from the tf odom_frame -> base_frame (read from /tf); else a nav_msgs/Odometry topic
max_odom_age: 0.25          # s; the newest odometry at or before an image stamp (extrapolated) must be this fresh;
                            # without it the last velocity predicts the motion
# Edge detection and ground projection (the crop is metric, in base_footprint)
crop_x_min: 0.30            # m; nearer ground is hidden by the robot's top plate
crop_x_max: 2.60            # m; farther, one image row spans more than about 10 cm
crop_y_max: 2.20            # m, |y| limit
line_width: 0.05            # m, marking width (sets the top-hat kernel of each image band; the thesis's maxLineWidth)
edge_threshold: 60          # gray levels a marking must stand out of its surroundings
point_spacing: 0.03         # m, edge pixels are thinned to about this ground spacing
# Road model and tracking
lane_width: 0.9             # m, nominal (marking centre to marking centre)
min_lane_width: 0.6
max_lane_width: 1.2
max_start_angle_diff: 60.0  # deg, heading range searched when a track starts
init_range: 1.4             # m of road used to start a track
gates: [0.15, 0.07]         # m, assignment gates of the fit passes per frame
converged: 0.01             # m; a pass correcting less ends the frame's fit (usually after one pass)
knot_spacing: 0.4           # m between B-spline knots of the centre-curve correction
smoothness: 4.0             # weight of the correction's bending
max_curvature: 0.8          # 1/m, centre-curve bend beyond which the track restarts (course minimum: 0.5)
min_line_points: 12         # inliers for a marking to be published as valid
min_points: 40              # inliers for the road to be found
lost_after: 5               # frames without a road before the track is dropped
identity_frames: 15         # frames of a solid "middle" beside a dashed "border" before the track restarts
track_ahead: 3.6            # m of centre curve kept ahead of the robot
log_period: 30.0            # s between status lines (found frames, processing time)
