cmake_minimum_required(VERSION 3.10)
project(carolo_global_planner)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CATKIN_DEPS carolo_nav_core carolo_costmap carolo_params roscpp geometry_msgs nav_msgs tf2 tf2_geometry_msgs
  dynamic_reconfigure)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
# Debian's pluginlib is the ament-built one: a CMake target, not a catkin component.
find_package(pluginlib REQUIRED)
# Live tuning: global_planner's reconfigure names (the plugin's server; the header
# carolo_global_planner/GlobalPlannerConfig.h).
generate_dynamic_reconfigure_options(cfg/GlobalPlanner.cfg)
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES carolo_global_planner_core carolo_global_planner
  CATKIN_DEPENDS ${CATKIN_DEPS})
include_directories(include ${catkin_INCLUDE_DIRS})

# The ROS-free core (carolo_params's header only): A*/Dijkstra on a CostGridView.
add_library(carolo_global_planner_core src/grid_planner.cpp src/planner_reconfigure.cpp)
target_compile_options(carolo_global_planner_core PRIVATE -Wall -Wextra)

# The plugin: adapts carolo_costmap::Costmap2DROS and the parameter server to the core.
add_library(carolo_global_planner src/global_planner_ros.cpp)
target_link_libraries(carolo_global_planner carolo_global_planner_core ${catkin_LIBRARIES} pluginlib::pluginlib)
add_dependencies(carolo_global_planner ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})

# The core on a grid from stdin, for test/test_grid_planner_scipy.py (a test tool, not a benchmark).
add_executable(plan_grid_cli src/plan_grid_cli.cpp)
target_link_libraries(plan_grid_cli carolo_global_planner_core)

# The road-slalom benchmark (bench/bench_road_slalom.py runs it); its map needs carolo_costmap's inflation.
add_executable(bench_road_slalom bench/bench_road_slalom.cpp)
target_link_libraries(bench_road_slalom carolo_global_planner_core ${catkin_LIBRARIES})
add_dependencies(bench_road_slalom ${catkin_EXPORTED_TARGETS})

install(TARGETS carolo_global_planner_core carolo_global_planner
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS plan_grid_cli bench_road_slalom RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS bench/bench_road_slalom.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES bgp_plugin.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_grid_planner test/test_grid_planner.cpp)
  target_link_libraries(test_grid_planner carolo_global_planner_core gtest_main)
  # A reconfigure request onto the parameters in use: checked like the parameters, refused whole.
  catkin_add_gtest(test_planner_reconfigure test/test_planner_reconfigure.cpp)
  target_link_libraries(test_planner_reconfigure carolo_global_planner_core gtest_main)
  # The road-slalom map (road_slalom.h, shared with the benchmark): a path to every reachable goal.
  catkin_add_gtest(test_road_slalom test/test_road_slalom.cpp)
  target_link_libraries(test_road_slalom carolo_global_planner_core ${catkin_LIBRARIES} gtest_main)

  # The plugin's initialize on a parameter server: a bad value stops it with the parameter's name.
  find_package(rostest REQUIRED)
  add_rostest_gtest(rt_global_planner_params test/global_planner_params.test test/rt_global_planner_params.cpp)
  target_link_libraries(rt_global_planner_params carolo_global_planner ${catkin_LIBRARIES})
  # dynamic_reconfigure on the running plugin: a value set is used, a bad one refused and read back.
  add_rostest_gtest(rt_global_planner_reconfigure test/global_planner_reconfigure.test
    test/rt_global_planner_reconfigure.cpp)
  target_link_libraries(rt_global_planner_reconfigure carolo_global_planner ${catkin_LIBRARIES})
endif()
