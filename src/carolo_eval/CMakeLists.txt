cmake_minimum_required(VERSION 3.10)
project(carolo_eval)

find_package(catkin REQUIRED COMPONENTS rospy carolo_msgs nav_msgs std_msgs rosgraph_msgs)

catkin_python_setup()

catkin_package(CATKIN_DEPENDS rospy carolo_msgs nav_msgs std_msgs rosgraph_msgs)

catkin_install_python(PROGRAMS nodes/tester nodes/road_evaluation scripts/run_scenario scripts/bag_metrics
  scripts/offline_lap scripts/replay_check scripts/bag_goal_quality scripts/odometry_test scripts/run_lap scripts/screenshot
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
endif()
