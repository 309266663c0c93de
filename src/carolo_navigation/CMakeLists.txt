cmake_minimum_required(VERSION 3.10)
project(carolo_navigation)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CATKIN_DEPS actionlib carolo_costmap carolo_global_planner carolo_nav_core carolo_params carolo_teb_planner
  geometry_msgs move_base_msgs roscpp std_srvs tf2 tf2_geometry_msgs tf2_ros)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
find_package(pluginlib REQUIRED)
find_package(Eigen3 REQUIRED)
catkin_package(INCLUDE_DIRS include LIBRARIES carolo_navigator CATKIN_DEPENDS ${CATKIN_DEPS})
include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})

# The navigator's state machine, free of ROS (no catkin libraries linked).
add_library(carolo_navigator src/navigator.cpp)

add_executable(move_base src/move_base.cpp src/move_base_node.cpp src/recovery_behaviors.cpp)
target_link_libraries(move_base carolo_navigator ${catkin_LIBRARIES} pluginlib::pluginlib)
add_dependencies(move_base ${catkin_EXPORTED_TARGETS})

# The planner benchmark (driven by bench/bench_planners.py): the ROS-free cores only, with the
# deployed configuration read from its source file (carolo_teb_planner_yaml, which brings yaml-cpp).
# By path, not through a dependency on carolo_bringup: that package depends on this one (a cycle in
# catkin's order).
add_executable(planner_benchmark bench/planner_benchmark.cpp)
target_compile_definitions(planner_benchmark
  PRIVATE CAROLO_NAVIGATION_YAML="${CMAKE_CURRENT_SOURCE_DIR}/../carolo_bringup/config/navigation.yaml"
  CAROLO_ROBOT_YAML="${CMAKE_CURRENT_SOURCE_DIR}/../carolo_description/config/arlobot.yaml")
if(TARGET carolo_global_planner_core AND TARGET carolo_teb_planner_core AND TARGET carolo_teb_planner_yaml)
  target_link_libraries(planner_benchmark carolo_global_planner_core carolo_teb_planner_core carolo_teb_planner_yaml)
else()
  target_link_libraries(planner_benchmark ${catkin_LIBRARIES})
endif()

install(TARGETS move_base planner_benchmark RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS carolo_navigator ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION} RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})


if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_velocity_limiter test/test_velocity_limiter.cpp)
  target_link_libraries(test_velocity_limiter gtest_main)
  catkin_add_gtest(test_navigator test/test_navigator.cpp)
  target_link_libraries(test_navigator carolo_navigator gtest_main)

  find_package(rostest REQUIRED)
  add_rostest(test/navigator_free.test)
  add_rostest(test/navigator_obstacle.test)
  add_rostest(test/navigator_blocked.test)
  add_rostest(test/navigator_sensor_timeout.test)
  add_rostest(test/navigator_bad_parameters.test)
  add_rostest(test/sim_navigation.test)
  add_rostest(test/sim_unreachable_goal.test)
endif()
