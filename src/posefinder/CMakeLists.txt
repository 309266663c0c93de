cmake_minimum_required(VERSION 3.10)
project(posefinder)

find_package(catkin REQUIRED COMPONENTS rospy dynamic_reconfigure carolo_msgs geometry_msgs nav_msgs std_msgs
  move_base_msgs)

catkin_python_setup()
generate_dynamic_reconfigure_options(cfg/PoseFinder.cfg)

catkin_package(CATKIN_DEPENDS rospy dynamic_reconfigure carolo_msgs geometry_msgs nav_msgs std_msgs move_base_msgs)

catkin_install_python(PROGRAMS nodes/posefinder DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
endif()
