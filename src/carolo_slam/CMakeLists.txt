cmake_minimum_required(VERSION 3.10)
project(carolo_slam)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(CATKIN_DEPS carolo_params roscpp rosbag sensor_msgs geometry_msgs nav_msgs map_msgs diagnostic_msgs tf2 tf2_ros
    tf2_eigen tf2_msgs)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
find_package(Eigen3 REQUIRED)
find_package(Ceres REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES carolo_slam_core carolo_slam_ros
  CATKIN_DEPENDS ${CATKIN_DEPS}
  DEPENDS EIGEN3 CERES
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# The ROS-free SLAM core: submap grids, scan matchers, pose graph, map files (sensor_msgs only for the cloud
# conversion, a header-only message type).
add_library(carolo_slam_core
  src/submap_grid.cpp
  src/scan_matcher.cpp
  src/pose_graph.cpp
  src/graph_slam.cpp
  src/map_io.cpp
  src/cloud_conversion.cpp
)
target_link_libraries(carolo_slam_core Ceres::ceres ${catkin_LIBRARIES})
add_dependencies(carolo_slam_core ${catkin_EXPORTED_TARGETS})

# ROS glue shared by the node and the offline runner: the options from private parameters
add_library(carolo_slam_ros src/ros_options.cpp)
target_link_libraries(carolo_slam_ros carolo_slam_core ${catkin_LIBRARIES})

add_executable(slam_node src/slam_node.cpp)
target_link_libraries(slam_node carolo_slam_ros carolo_slam_core ${catkin_LIBRARIES})

add_executable(slam_offline src/slam_offline.cpp)
target_link_libraries(slam_offline carolo_slam_ros carolo_slam_core ${catkin_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_scan_matcher test/test_scan_matcher.cpp)
  target_link_libraries(test_scan_matcher carolo_slam_core)
  catkin_add_gtest(test_graph_slam test/test_graph_slam.cpp)
  target_link_libraries(test_graph_slam carolo_slam_core)
  catkin_add_gtest(test_map_io test/test_map_io.cpp)
  target_link_libraries(test_map_io carolo_slam_core)
  catkin_add_gtest(test_cloud_conversion test/test_cloud_conversion.cpp)
  target_link_libraries(test_cloud_conversion carolo_slam_core ${catkin_LIBRARIES})
  find_package(rostest REQUIRED)
  add_rostest(test/slam_node.test)
  add_rostest(test/slam_node_clock_reset.test)
  add_rostest(test/slam_offline.test)
endif()

install(TARGETS carolo_slam_core carolo_slam_ros slam_node slam_offline
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
