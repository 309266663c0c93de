<?xml version="1.0"?>
<package format="2">
  <name>carolo_course</name>
  <version>0.1.0</version>
  <description>The ROS-free model of the world the stack drives in: road courses (tracks), scenarios
    with obstacles and scheduled faults, the robot configuration, the random course generator,
    rotations and planar geometry, and the true road markings for evaluation. Used by the simulator,
    the evaluation and the tests; it imports no ROS package.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>python3-jsonschema</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>python3-hypothesis</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
