<?xml version="1.0"?>
<package format="2">
  <name>carolo_bringup</name>
  <version>0.1.0</version>
  <description>Launch files, configuration, rviz views and run tools of the Carolo stack.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>carolo_sim</exec_depend>
  <exec_depend>carolo_description</exec_depend>
  <exec_depend>carolo_localization</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>rostopic</exec_depend>
  <test_depend>rostest</test_depend>
</package>
