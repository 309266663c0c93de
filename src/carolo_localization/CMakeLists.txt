cmake_minimum_required(VERSION 3.10)
project(carolo_localization)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS
  nodes/ekf_node
  bench/bench_ekf.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/ekf_inputs.test)
  add_rostest(test/bad_parameter.test)
endif()
