cmake_minimum_required(VERSION 3.10)
project(carolo_teb_planner)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CATKIN_DEPS carolo_nav_core carolo_costmap carolo_params roscpp geometry_msgs nav_msgs std_msgs tf2 tf2_ros
  tf2_geometry_msgs dynamic_reconfigure)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
# Debian's pluginlib is the ament-built one: a CMake target, not a catkin component.
find_package(pluginlib REQUIRED)
find_package(Ceres REQUIRED)
find_package(Eigen3 REQUIRED)
# Debian's libyaml-cpp-dev ships a CMake config with the target yaml-cpp.
find_package(yaml-cpp REQUIRED)
# Live tuning: teb_local_planner's reconfigure names (the plugin's server; the header
# carolo_teb_planner/TebLocalPlannerReconfigureConfig.h).
generate_dynamic_reconfigure_options(cfg/TebLocalPlannerReconfigure.cfg)
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES carolo_teb_planner_core carolo_teb_planner carolo_teb_planner_yaml
  CATKIN_DEPENDS ${CATKIN_DEPS}
  DEPENDS EIGEN3)
include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})

# The ROS-free core (carolo_params's header only): configuration, the band, the ceres cost terms and
# optimisation, obstacles, the feasibility check, the planner tying them.
add_library(carolo_teb_planner_core
  src/teb_config.cpp
  src/band.cpp
  src/band_optimizer.cpp
  src/obstacles.cpp
  src/feasibility.cpp
  src/speed_profile.cpp
  src/teb_planner.cpp
  src/teb_reconfigure.cpp)
target_link_libraries(carolo_teb_planner_core Ceres::ceres)
target_compile_options(carolo_teb_planner_core PRIVATE -Wall -Wextra)

# YamlParams, a parameter YAML file as a parameter source for the tests and the benchmark (the plugin
# reads the parameter server): the cores and the plugin stay free of yaml-cpp, and its headers stay out
# of yaml_params.h.
add_library(carolo_teb_planner_yaml src/yaml_params.cpp)
target_link_libraries(carolo_teb_planner_yaml yaml-cpp)
target_compile_options(carolo_teb_planner_yaml PRIVATE -Wall -Wextra)

# The plugin: adapts carolo_costmap::Costmap2DROS, the parameter server and the global plan to the core.
add_library(carolo_teb_planner src/teb_local_planner_ros.cpp)
target_link_libraries(carolo_teb_planner carolo_teb_planner_core ${catkin_LIBRARIES} pluginlib::pluginlib)
add_dependencies(carolo_teb_planner ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})

install(TARGETS carolo_teb_planner_core carolo_teb_planner carolo_teb_planner_yaml
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES blp_plugin.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The tests run the deployed configuration, read from its source file. By path, not through a
  # test_depend on carolo_bringup: carolo_bringup depends on every node package, this one included,
  # so that would be a cycle in catkin's order.
  set(CAROLO_NAVIGATION_YAML "${CMAKE_CURRENT_SOURCE_DIR}/../carolo_bringup/config/navigation.yaml")
  set(CAROLO_ROBOT_YAML "${CMAKE_CURRENT_SOURCE_DIR}/../carolo_description/config/arlobot.yaml")
  catkin_add_gtest(test_teb_planner test/test_teb_planner.cpp)
  target_link_libraries(test_teb_planner carolo_teb_planner_core carolo_teb_planner_yaml gtest_main)
  target_compile_definitions(test_teb_planner PRIVATE CAROLO_NAVIGATION_YAML="${CAROLO_NAVIGATION_YAML}"
    CAROLO_ROBOT_YAML="${CAROLO_ROBOT_YAML}")
  catkin_add_gtest(test_speed_profile test/test_speed_profile.cpp)
  target_link_libraries(test_speed_profile carolo_teb_planner_core carolo_teb_planner_yaml gtest_main)
  target_compile_definitions(test_speed_profile PRIVATE CAROLO_NAVIGATION_YAML="${CAROLO_NAVIGATION_YAML}"
    CAROLO_ROBOT_YAML="${CAROLO_ROBOT_YAML}")
  catkin_add_gtest(test_goal_approach test/test_goal_approach.cpp)
  target_link_libraries(test_goal_approach carolo_teb_planner_core carolo_teb_planner_yaml gtest_main)
  target_compile_definitions(test_goal_approach PRIVATE CAROLO_NAVIGATION_YAML="${CAROLO_NAVIGATION_YAML}"
    CAROLO_ROBOT_YAML="${CAROLO_ROBOT_YAML}")
  catkin_add_gtest(test_teb_params test/test_teb_params.cpp)
  # yaml-cpp directly too: the test lists the deployed file's keys itself, independent of YamlParams.
  target_link_libraries(test_teb_params carolo_teb_planner_core carolo_teb_planner_yaml yaml-cpp gtest_main)
  target_compile_definitions(test_teb_params PRIVATE CAROLO_NAVIGATION_YAML="${CAROLO_NAVIGATION_YAML}"
    CAROLO_ROBOT_YAML="${CAROLO_ROBOT_YAML}")
  # A reconfigure request onto the configuration in use: checked like the parameters, refused whole.
  catkin_add_gtest(test_teb_reconfigure test/test_teb_reconfigure.cpp)
  target_link_libraries(test_teb_reconfigure carolo_teb_planner_core carolo_teb_planner_yaml gtest_main)
  target_compile_definitions(test_teb_reconfigure PRIVATE CAROLO_NAVIGATION_YAML="${CAROLO_NAVIGATION_YAML}"
    CAROLO_ROBOT_YAML="${CAROLO_ROBOT_YAML}")

  # The plugin's initialize on a parameter server: a bad value stops it with the parameter's name.
  find_package(rostest REQUIRED)
  add_rostest_gtest(rt_teb_plugin_params test/teb_plugin_params.test test/rt_teb_plugin_params.cpp)
  target_link_libraries(rt_teb_plugin_params carolo_teb_planner ${catkin_LIBRARIES})
  # dynamic_reconfigure on the running plugin: a value set is used, a bad one refused and read back.
  add_rostest_gtest(rt_teb_reconfigure test/teb_reconfigure.test test/rt_teb_reconfigure.cpp)
  target_link_libraries(rt_teb_reconfigure carolo_teb_planner ${catkin_LIBRARIES})
endif()
