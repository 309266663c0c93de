cmake_minimum_required(VERSION 3.10)
project(posefinder)

find_package(catkin REQUIRED COMPONENTS rospy dynamic_reconfigure carolo_msgs geometry_msgs nav_msgs sensor_msgs std_msgs
  move_base_msgs)

catkin_python_setup()
generate_dynamic_reconfigure_options(cfg/PoseFinder.cfg)

catkin_package(CATKIN_DEPENDS rospy dynamic_reconfigure carolo_msgs geometry_msgs nav_msgs sensor_msgs std_msgs move_base_msgs)

catkin_install_python(PROGRAMS nodes/posefinder bench/bench_posefinder.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/posefinder_node.test)
  add_rostest(test/goals_on_lane.test)
endif()
