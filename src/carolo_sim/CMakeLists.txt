cmake_minimum_required(VERSION 3.10)
project(carolo_sim)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS geometry_msgs nav_msgs roscpp sensor_msgs std_msgs)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
catkin_python_setup()
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_camera
  CATKIN_DEPENDS geometry_msgs nav_msgs roscpp sensor_msgs std_msgs
)

include_directories(include ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# ROS-free core of the camera: the Python simulator's renderer (carolo_sim/camera.py) in C++.
add_library(${PROJECT_NAME}_camera src/camera_renderer.cpp)
target_link_libraries(${PROJECT_NAME}_camera ${OpenCV_LIBS})
target_compile_options(${PROJECT_NAME}_camera PRIVATE -Wall -Wextra -O2)

add_executable(camera_renderer src/camera_renderer_node.cpp)
target_link_libraries(camera_renderer ${PROJECT_NAME}_camera ${catkin_LIBRARIES} ${OpenCV_LIBS})
target_compile_options(camera_renderer PRIVATE -Wall -Wextra -O2)
add_dependencies(camera_renderer ${catkin_EXPORTED_TARGETS})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_camera_renderer test/test_camera_renderer.cpp)
  target_link_libraries(test_camera_renderer ${PROJECT_NAME}_camera gtest_main)
  find_package(rostest REQUIRED)
  add_rostest(test/camera_renderer.test)
  add_rostest(test/oracle_lap.test)
  add_rostest(test/sim_ros.test)
endif()

catkin_install_python(PROGRAMS nodes/simulator nodes/oracle_driver nodes/camera_renderer_py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS camera_renderer ${PROJECT_NAME}_camera
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

add_executable(bench_camera_renderer bench/bench_camera_renderer.cpp)
target_link_libraries(bench_camera_renderer ${PROJECT_NAME}_camera ${OpenCV_LIBS})
install(TARGETS bench_camera_renderer RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

add_executable(bench_topic_sink bench/topic_sink.cpp)
target_link_libraries(bench_topic_sink ${catkin_LIBRARIES})
add_dependencies(bench_topic_sink ${catkin_EXPORTED_TARGETS})
install(TARGETS bench_topic_sink RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
