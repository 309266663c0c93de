cmake_minimum_required(VERSION 3.10)
project(carolo_filters)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS carolo_params roscpp sensor_msgs)
# yaml-cpp (Debian's libyaml-cpp-dev, target yaml-cpp) only for the benchmark and the gtest: they read the
# robot's lidar from the robot config, the one source of the robot's numbers. The library and the node
# get theirs from the scan messages and parameters.
find_package(yaml-cpp REQUIRED)
set(ROBOT_CONFIG "${CMAKE_CURRENT_SOURCE_DIR}/../carolo_description/config/arlobot.yaml")

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES carolo_filters_core
  CATKIN_DEPENDS carolo_params roscpp sensor_msgs
)

include_directories(include ${catkin_INCLUDE_DIRS})

# ROS-free core.
add_library(carolo_filters_core src/shadow_filter.cpp)
target_compile_options(carolo_filters_core PRIVATE -Wall -Wextra -O2)

add_executable(scan_shadow_filter src/scan_shadow_filter_node.cpp)
target_link_libraries(scan_shadow_filter carolo_filters_core ${catkin_LIBRARIES})
add_dependencies(scan_shadow_filter ${catkin_EXPORTED_TARGETS})

add_executable(bench_shadow_filter bench/bench_shadow_filter.cpp)
# The benchmark shares the gtest's reader of the robot's lidar (test/robot_lidar.h).
target_include_directories(bench_shadow_filter PRIVATE test)
target_link_libraries(bench_shadow_filter carolo_filters_core yaml-cpp)
target_compile_definitions(bench_shadow_filter PRIVATE ROBOT_CONFIG="${ROBOT_CONFIG}")

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_shadow_filter test/test_shadow_filter.cpp)
  target_link_libraries(test_shadow_filter carolo_filters_core yaml-cpp gtest_main)
  target_compile_definitions(test_shadow_filter PRIVATE ROBOT_CONFIG="${ROBOT_CONFIG}")
  find_package(rostest REQUIRED)
  add_rostest(test/shadow_filter_sim.test)
  add_rostest(test/scan_shadow_filter_bad_params.test)
endif()

install(TARGETS carolo_filters_core scan_shadow_filter bench_shadow_filter
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS bench/bench_shadow_filter.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
