cmake_minimum_required(VERSION 3.10)
project(carolo_sim)
find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()
catkin_install_python(PROGRAMS nodes/simulator nodes/oracle_driver nodes/camera_renderer nodes/random_scenario
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY tracks scenarios DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
