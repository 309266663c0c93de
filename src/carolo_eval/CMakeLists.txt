cmake_minimum_required(VERSION 3.10)
project(carolo_eval)

find_package(catkin REQUIRED COMPONENTS rospy carolo_msgs nav_msgs std_msgs rosgraph_msgs)

catkin_python_setup()

catkin_package(CATKIN_DEPENDS rospy carolo_msgs nav_msgs std_msgs rosgraph_msgs)

catkin_install_python(PROGRAMS nodes/tester nodes/road_evaluation scripts/run_scenario scripts/bag_metrics
  scripts/offline_lap scripts/replay_check scripts/bag_goal_quality scripts/odometry_test scripts/run_lap scripts/screenshot
  scripts/speed_sweep
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/closed_loop_camera_dark.test)
  add_rostest(test/closed_loop_default.test)
  add_rostest(test/closed_loop_lidar_stop.test)
  add_rostest(test/closed_loop_obstacles_left.test)
  add_rostest(test/closed_loop_obstacles_right.test)
  add_rostest(test/closed_loop_slalom.test)
  add_rostest(test/closed_loop_tight.test)
  add_rostest(test/odometry_circle.test)
  add_rostest(test/odometry_laps.test)
  add_rostest(test/road_lap.test)
  add_rostest(test/road_lap_obstacles_right.test)
  add_rostest(test/run_scenario_oracle.test)
endif()
