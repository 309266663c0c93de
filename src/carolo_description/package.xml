<?xml version="1.0"?>
<package format="2">
  <name>carolo_description</name>
  <version>0.1.0</version>
  <description>xacro URDF of the ArloBot and its per-robot configuration (geometry and sensors).</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>rostest</test_depend>
</package>
