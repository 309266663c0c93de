cmake_minimum_required(VERSION 3.10)
project(road_detection)

find_package(catkin REQUIRED COMPONENTS rospy carolo_msgs sensor_msgs geometry_msgs nav_msgs std_msgs)

catkin_python_setup()

catkin_package(CATKIN_DEPENDS rospy carolo_msgs sensor_msgs geometry_msgs nav_msgs std_msgs)

catkin_install_python(PROGRAMS nodes/road_detection nodes/road_record_evaluation
  bench/bench_road_detection.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
