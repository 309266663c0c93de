"""carolo_localization: a planar EKF doing robot_localization's job (wheel odometry + IMU + cmd_vel)."""
