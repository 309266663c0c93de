<?xml version="1.0"?>
<package format="2">
  <name>carolo_testing</name>
  <version>0.1.0</version>
  <description>Test and benchmark support of the Carolo stack: launch sessions on a free master
    port, wall-clock waits on conditions, lap progress from ground truth, benchmark results with
    the machine's figures and process CPU. A test_depend of the packages whose tests use it.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>carolo_course</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rostest</exec_depend>
  <exec_depend>rosbash</exec_depend>
  <exec_depend>catkin</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-psutil</exec_depend>
  <exec_depend>genpy</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <test_depend>python3-pytest</test_depend>
</package>
