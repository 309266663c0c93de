# The thesis's robot_localization configuration (§6.1.1), for carolo_localization's ekf_node.
# Parameter names and vector orders are robot_localization's:
#   15-vectors: x y z roll pitch yaw vx vy vz vroll vpitch vyaw ax ay az
#   control vectors: vx vy vz vroll vpitch vyaw
frequency: 50                 # Hz; the thesis ran 100, the stack's contract is 50 (higher works)
sensor_timeout: 0.1           # s without any measurement -> predict only (covariance grows)
sensor_warning_timeout: 1.0   # s a configured sensor may be silent before a (throttled) warning; not in r_l
two_d_mode: true
publish_tf: true
map_frame: map
odom_frame: odom
base_link_frame: base_footprint
world_frame: odom

# Wheel odometry: velocities only (its pose is integrated from them; vy = 0 tells the filter
# the differential drive does not slide sideways).
odom0: encoder_odom
odom0_config: [false, false, false,
               false, false, false,
               true,  true,  false,
               false, false, true,
               false, false, false]
odom0_queue_size: 50   # a deep queue: under CPU load late data is fused (rewound), not dropped
odom0_differential: false
odom0_relative: false
odom0_twist_rejection_threshold: 10.0

# IMU: yaw and yaw rate (no acceleration: integrating it twice only adds drift).
# Absolute yaw (not relative): with relative, the first reading's noise would become a heading offset for
# the whole run; absolute readings average it out. odom then shares the IMU's heading reference.
imu0: imu/data
imu0_config: [false, false, false,
              false, false, true,
              false, false, false,
              false, false, true,
              false, false, false]
imu0_queue_size: 100
imu0_differential: false
imu0_relative: false
imu0_remove_gravitational_acceleration: true
imu0_pose_rejection_threshold: 10.0
imu0_twist_rejection_threshold: 10.0

# cmd_vel as control input; the timeout must exceed the controller period. The limits are the local
# planner's (navigation.yaml TebLocalPlannerROS acc_lim_x, acc_lim_theta): the commands ramp no faster,
# so the base follows them no faster (carolo_localization's test_params checks the two files agree).
use_control: true
stamped_control: false
control_config: [true, false, false, false, false, true]
control_timeout: 0.3
acceleration_limits: [0.5, 0.0, 0.0, 0.0, 0.0, 1.5]
deceleration_limits: [0.5, 0.0, 0.0, 0.0, 0.0, 1.5]
acceleration_gains: [0.8, 0.0, 0.0, 0.0, 0.0, 0.9]
deceleration_gains: [1.0, 0.0, 0.0, 0.0, 0.0, 1.0]

# Late data (IMU and wheel odometry interleave, lag under CPU load): rewind up to 1 s instead of dropping.
smooth_lagged_data: true
history_length: 1.0

process_noise_covariance: [0.05, 0,    0,    0,    0,    0,    0,     0,     0,    0,    0,    0,    0,    0,    0,
                           0,    0.05, 0,    0,    0,    0,    0,     0,     0,    0,    0,    0,    0,    0,    0,
                           0,    0,    0.06, 0,    0,    0,    0,     0,     0,    0,    0,    0,    0,    0,    0,
                           0,    0,    0,    0.03, 0,    0,    0,     0,     0,    0,    0,    0,    0,    0,    0,
                           0,    0,    0,    0,    0.03, 0,    0,     0,     0,    0,    0,    0,    0,    0,    0,
                           0,    0,    0,    0,    0,    0.06, 0,     0,     0,    0,    0,    0,    0,    0,    0,
                           0,    0,    0,    0,    0,    0,    0.025, 0,     0,    0,    0,    0,    0,    0,    0,
                           0,    0,    0,    0,    0,    0,    0,     0.025, 0,    0,    0,    0,    0,    0,    0,
                           0,    0,    0,    0,    0,    0,    0,     0,     0.04, 0,    0,    0,    0,    0,    0,
                           0,    0,    0,    0,    0,    0,    0,     0,     0,    0.01, 0,    0,    0,    0,    0,
                           0,    0,    0,    0,    0,    0,    0,     0,     0,    0,    0.01, 0,    0,    0,    0,
                           0,    0,    0,    0,    0,    0,    0,     0,     0,    0,    0,    0.02, 0,    0,    0,
                           0,    0,    0,    0,    0,    0,    0,     0,     0,    0,    0,    0,    0.01, 0,    0,
                           0,    0,    0,    0,    0,    0,    0,     0,     0,    0,    0,    0,    0,    0.01, 0,
                           0,    0,    0,    0,    0,    0,    0,     0,     0,    0,    0,    0,    0,    0,    0.015]

initial_estimate_covariance: [1.0e-9, 0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,
                              0,    1.0e-9, 0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,
                              0,    0,    1.0e-9, 0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,
                              0,    0,    0,    1.0e-9, 0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,
                              0,    0,    0,    0,    1.0e-9, 0,    0,    0,    0,    0,    0,    0,    0,    0,    0,
                              0,    0,    0,    0,    0,    1.0e-9, 0,    0,    0,    0,    0,    0,    0,    0,    0,
                              0,    0,    0,    0,    0,    0,    1.0e-9, 0,    0,    0,    0,    0,    0,    0,    0,
                              0,    0,    0,    0,    0,    0,    0,    1.0e-9, 0,    0,    0,    0,    0,    0,    0,
                              0,    0,    0,    0,    0,    0,    0,    0,    1.0e-9, 0,    0,    0,    0,    0,    0,
                              0,    0,    0,    0,    0,    0,    0,    0,    0,    1.0e-9, 0,    0,    0,    0,    0,
                              0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    1.0e-9, 0,    0,    0,    0,
                              0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    1.0e-9, 0,    0,    0,
                              0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    1.0e-9, 0,    0,
                              0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    1.0e-9, 0,
                              0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    1.0e-9]
