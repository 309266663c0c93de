cmake_minimum_required(VERSION 3.10)
project(carolo_teb_planner)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(catkin REQUIRED COMPONENTS carolo_nav_core carolo_costmap roscpp geometry_msgs nav_msgs
  tf2 tf2_ros tf2_geometry_msgs)
find_package(pluginlib REQUIRED)
find_package(Ceres REQUIRED)
find_package(Eigen3 REQUIRED)
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES carolo_teb_planner_core carolo_teb_planner
  CATKIN_DEPENDS carolo_nav_core carolo_costmap roscpp geometry_msgs nav_msgs tf2 tf2_ros tf2_geometry_msgs)
include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})

# The ROS-free core: band, ceres optimisation, feasibility check, command.
add_library(carolo_teb_planner_core src/teb_config.cpp src/teb_planner.cpp)
target_link_libraries(carolo_teb_planner_core Ceres::ceres)
target_compile_options(carolo_teb_planner_core PRIVATE -Wall -Wextra)

# The plugin: adapts carolo_costmap::Costmap2DROS and the global plan to the core.
add_library(carolo_teb_planner src/teb_local_planner_ros.cpp)
target_link_libraries(carolo_teb_planner carolo_teb_planner_core ${catkin_LIBRARIES} pluginlib::pluginlib)
add_dependencies(carolo_teb_planner ${catkin_EXPORTED_TARGETS})

install(TARGETS carolo_teb_planner_core carolo_teb_planner
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES blp_plugin.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_teb_planner test/test_teb_planner.cpp)
  target_link_libraries(test_teb_planner carolo_teb_planner_core gtest_main)
  catkin_add_gtest(test_goal_approach test/test_goal_approach.cpp)
  target_link_libraries(test_goal_approach carolo_teb_planner_core gtest_main)
endif()
