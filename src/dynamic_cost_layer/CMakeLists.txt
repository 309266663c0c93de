cmake_minimum_required(VERSION 3.10)
project(dynamic_cost_layer)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(CATKIN_DEPS carolo_costmap carolo_params roscpp sensor_msgs geometry_msgs std_srvs tf2 tf2_ros tf2_geometry_msgs)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
# Debian's pluginlib is the ament-built one; it exports the pluginlib::pluginlib target.
find_package(pluginlib REQUIRED)
# yaml-cpp (Debian's libyaml-cpp-dev, target yaml-cpp) only for bench_global_costmap: carolo_costmap's
# bench_support.h reads the robot's lidar from the robot config, the one source of the robot's numbers.
find_package(yaml-cpp REQUIRED)
set(ROBOT_CONFIG "${CMAKE_CURRENT_SOURCE_DIR}/../carolo_description/config/arlobot.yaml")

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES dynamic_cost_layer_core dynamic_cost_layer
  CATKIN_DEPENDS ${CATKIN_DEPS}
)

include_directories(include ${catkin_INCLUDE_DIRS})

# ROS-free core: disc rasterisation and cloud checks.
add_library(dynamic_cost_layer_core src/disc_rasterizer.cpp src/cloud_validation.cpp)
target_compile_options(dynamic_cost_layer_core PRIVATE -Wall -Wextra -O2)

# The layer plugin (ROS glue).
add_library(dynamic_cost_layer src/dynamic_cost_layer.cpp)
target_link_libraries(dynamic_cost_layer dynamic_cost_layer_core ${catkin_LIBRARIES} pluginlib::pluginlib)
add_dependencies(dynamic_cost_layer ${catkin_EXPORTED_TARGETS})
target_compile_options(dynamic_cost_layer PRIVATE -Wall -Wextra)

add_executable(bench_dynamic_layer bench/bench_dynamic_layer.cpp)
target_link_libraries(bench_dynamic_layer dynamic_cost_layer_core)

# The global-costmap update with carolo_costmap's layers; carolo_costmap_layers is a target of the same
# catkin_make build (carolo_costmap does not export it in catkin_package LIBRARIES).
if(TARGET carolo_costmap_layers)
  add_executable(bench_global_costmap bench/bench_global_costmap.cpp)
  target_link_libraries(bench_global_costmap dynamic_cost_layer carolo_costmap_layers ${catkin_LIBRARIES} yaml-cpp)
  target_compile_definitions(bench_global_costmap PRIVATE ROBOT_CONFIG="${ROBOT_CONFIG}")
  install(TARGETS bench_global_costmap RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_disc_rasterizer test/test_disc_rasterizer.cpp)
  target_link_libraries(test_disc_rasterizer dynamic_cost_layer_core gtest_main)
  catkin_add_gtest(test_cloud_validation test/test_cloud_validation.cpp)
  target_link_libraries(test_cloud_validation dynamic_cost_layer_core gtest_main)
  find_package(rostest REQUIRED)
  add_rostest(test/dynamic_layer.test)
  add_rostest(test/dynamic_layer_bad_params.test)
endif()

install(TARGETS dynamic_cost_layer_core dynamic_cost_layer bench_dynamic_layer
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS bench/bench_dynamic_layer.py bench/bench_global_costmap.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
