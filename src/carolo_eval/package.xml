<?xml version="1.0"?>
<package format="2">
  <name>carolo_eval</name>
  <version>0.1.0</version>
  <description>Ground-truth evaluation of runs (the thesis's tester node and rosbag analysis): lane
    offset, departures, avoidances and the Carolo merge rule, collisions, laps, detection rate,
    real-time factor; run_scenario runs one scenario headless and writes metrics.json and a bag.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rospy</depend>
  <depend>carolo_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <exec_depend>carolo_sim</exec_depend>
  <exec_depend>carolo_bringup</exec_depend>
  <exec_depend>carolo_description</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rospkg</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <test_depend>rostest</test_depend>
</package>
