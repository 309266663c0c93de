cmake_minimum_required(VERSION 3.10)
project(carolo_costmap)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(CATKIN_DEPS carolo_params roscpp geometry_msgs sensor_msgs nav_msgs map_msgs std_srvs tf2 tf2_ros
    tf2_geometry_msgs tf2_sensor_msgs message_filters xmlrpcpp)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
# Debian's pluginlib is the ament-built one (with a catkin/rospack fallback); it exports a CMake target.
find_package(pluginlib REQUIRED)
find_package(Boost REQUIRED COMPONENTS system)
# yaml-cpp (Debian's libyaml-cpp-dev, target yaml-cpp) only for the benchmark: bench_support.h reads the
# robot's lidar from the robot config, the one source of the robot's numbers. The libraries and the node
# do not use it.
find_package(yaml-cpp REQUIRED)
set(ROBOT_CONFIG "${CMAKE_CURRENT_SOURCE_DIR}/../carolo_description/config/arlobot.yaml")

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES carolo_costmap
  CATKIN_DEPENDS ${CATKIN_DEPS}
  DEPENDS Boost
)

include_directories(include ${catkin_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS})

# The grid, the layer framework, footprints, the ROS-free cores of the standard layers, and the
# Costmap2DROS wrapper (what a navigator links against).
add_library(carolo_costmap
  src/costmap_2d.cpp
  src/layer.cpp
  src/costmap_layer.cpp
  src/layered_costmap.cpp
  src/footprint.cpp
  src/footprint_params.cpp
  src/obstacle_grid.cpp
  src/inflation.cpp
  src/observation_buffer.cpp
  src/costmap_2d_publisher.cpp
  src/costmap_2d_ros.cpp
  src/costmap_snapshot.cpp
)
target_link_libraries(carolo_costmap ${catkin_LIBRARIES} pluginlib::pluginlib)
add_dependencies(carolo_costmap ${catkin_EXPORTED_TARGETS})

# The standard layers as pluginlib plugins (costmap_plugins.xml).
add_library(carolo_costmap_layers
  src/obstacle_layer.cpp
  src/inflation_layer.cpp
)
target_link_libraries(carolo_costmap_layers carolo_costmap ${catkin_LIBRARIES} pluginlib::pluginlib)

add_executable(costmap_node src/costmap_node.cpp)
target_link_libraries(costmap_node carolo_costmap ${catkin_LIBRARIES})

# Benchmark driver (bench/bench_costmap.py); not test_* so the gtest collector skips it.
add_executable(bench_costmap_update bench/bench_costmap_update.cpp)
target_link_libraries(bench_costmap_update carolo_costmap carolo_costmap_layers ${catkin_LIBRARIES} yaml-cpp)
target_compile_definitions(bench_costmap_update PRIVATE ROBOT_CONFIG="${ROBOT_CONFIG}")

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_costmap_core test/test_costmap_core.cpp)
  target_link_libraries(test_costmap_core carolo_costmap ${catkin_LIBRARIES})
  catkin_add_gtest(test_costmap_layers test/test_costmap_layers.cpp)
  target_link_libraries(test_costmap_layers carolo_costmap carolo_costmap_layers ${catkin_LIBRARIES})
  catkin_add_gtest(test_costmap_snapshot test/test_costmap_snapshot.cpp)
  target_link_libraries(test_costmap_snapshot carolo_costmap ${catkin_LIBRARIES})
  find_package(rostest REQUIRED)
  add_rostest(test/costmap_node.test)
  add_rostest(test/costmap_node_bad_params.test)
  # A gtest that needs a ROS master (searchParam), run only by footprint_search.test; named rt_* so
  # that the collector of the standalone test_* gtests (tests/test_gtests.py) leaves it out.
  catkin_add_executable_with_gtest(rt_footprint_search test/rt_footprint_search.cpp EXCLUDE_FROM_ALL)
  target_link_libraries(rt_footprint_search carolo_costmap carolo_costmap_layers ${catkin_LIBRARIES})
  add_dependencies(tests rt_footprint_search)
  add_rostest(test/footprint_search.test DEPENDENCIES rt_footprint_search)
endif()

install(TARGETS carolo_costmap carolo_costmap_layers costmap_node bench_costmap_update
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES costmap_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS bench/bench_costmap.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
