<?xml version="1.0"?>
<package format="2">
  <name>carolo_bringup</name>
  <version>0.1.0</version>
  <description>Launch files, the deployed configuration (config/: the single source of every node's
    parameters) and rviz views of the Carolo stack. It starts the packages it depends on.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>carolo_sim</exec_depend>
  <exec_depend>carolo_description</exec_depend>
  <exec_depend>carolo_localization</exec_depend>
  <exec_depend>carolo_filters</exec_depend>
  <exec_depend>road_detection</exec_depend>
  <exec_depend>markfreespace</exec_depend>
  <exec_depend>carolo_navigation</exec_depend>
  <exec_depend>posefinder</exec_depend>
  <exec_depend>carolo_slam</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rviz</exec_depend>
</package>
