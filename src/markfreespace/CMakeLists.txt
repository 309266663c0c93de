cmake_minimum_required(VERSION 3.10)
project(markfreespace)

find_package(catkin REQUIRED COMPONENTS rospy dynamic_reconfigure carolo_msgs sensor_msgs geometry_msgs std_msgs)

catkin_python_setup()
generate_dynamic_reconfigure_options(cfg/MarkFreeSpace.cfg)

catkin_package(CATKIN_DEPENDS rospy dynamic_reconfigure carolo_msgs sensor_msgs geometry_msgs std_msgs)

catkin_install_python(PROGRAMS nodes/markfreespace bench/bench_markfreespace.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/markfreespace.test)
  add_rostest(test/markfreespace_sync.test)
  add_rostest(test/bad_parameter.test)
endif()
