# What a vehicle's drivers must provide to robot.launch: the one file check_robot takes its expectations
# from. Topics, types and rates are those of the project's interface contract (shared/reference/
# interfaces.md, table "Topics"); frame names are the links of carolo_description's URDF; the tf chain is
# REP 105 as the contract states it. A vehicle with other rates edits a copy: check_robot --interface FILE.
topics:
  scan:
    type: sensor_msgs/LaserScan
    rate: 10.0                    # Hz
    frame_id: hokuyo_link
    launch_arg: scan_topic        # robot.launch's remapping argument for this topic
  camera/image_raw:
    type: sensor_msgs/Image
    rate: 30.0
    frame_id: camera_optical_frame
    launch_arg: image_topic
  camera/camera_info:
    type: sensor_msgs/CameraInfo
    rate: 30.0
    frame_id: camera_optical_frame
    launch_arg: camera_info_topic
  imu/data:
    type: sensor_msgs/Imu
    rate: 100.0
    frame_id: imu_link
    launch_arg: imu_topic
  encoder_odom:
    type: nav_msgs/Odometry
    rate: 50.0
    frame_id: odom
    child_frame_id: base_footprint
    launch_arg: odom_topic
  joint_states:                   # only the wheels' tf (rviz) needs it: a missing one is a warning
    type: sensor_msgs/JointState
    rate: 50.0
    required: false
    launch_arg: joint_states_topic

camera:
  image: camera/image_raw
  info: camera/camera_info
  encodings: [mono8, rgb8, bgr8, rgba8, bgra8, 8UC1, 8UC3]   # what road_detection converts (edges.CHANNELS)

# the vehicle's drive subscribes this; the EKF (use_control) does too, so it does not count as a driver
cmd_vel:
  topic: cmd_vel
  type: geometry_msgs/Twist
  stack_subscribers: [/ekf_se]
  launch_arg: cmd_vel_topic

tf:
  # REP 105, parent first: map -> odom (SLAM; without it no map frame, a warning), odom -> base_footprint
  # (the EKF of robot.launch), base_footprint -> base_link (robot_state_publisher)
  chain: [map, odom, base_footprint, base_link]
  optional_edges: [[map, odom]]
  # every sensor frame above must be reachable from this frame
  robot_frame: base_footprint

rate_tolerance: 0.2               # measured < (1 - this) x rate: error (slow); > (1 + this) x rate: warning
max_stamp_offset: 0.5             # s, |receipt time - header.stamp| above this: error (clock or latency)
