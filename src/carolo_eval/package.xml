<?xml version="1.0"?>
<package format="2">
  <name>carolo_eval</name>
  <version>0.1.0</version>
  <description>Evaluation of runs against ground truth (the thesis's tester node and rosbag analysis):
    lane offset, departures, avoidances and the Carolo merge rule, collisions, laps, detection rate,
    real-time factor; run_scenario runs one scenario headless and writes metrics.json and a bag. Also
    the ground-truth and offline tools of the robot-side packages: road detection's evaluation node,
    offline lap and replay check, the PoseFinder's goal quality from a bag, the odometry tests, the
    oracle lap (run_lap), headless rviz screenshots and the closed-loop stack benchmark.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rospy</depend>
  <depend>carolo_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>actionlib_msgs</depend>
  <depend>move_base_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <exec_depend>carolo_course</exec_depend>
  <exec_depend>carolo_testing</exec_depend>
  <exec_depend>carolo_sim</exec_depend>
  <exec_depend>carolo_bringup</exec_depend>
  <exec_depend>carolo_description</exec_depend>
  <exec_depend>carolo_localization</exec_depend>
  <exec_depend>road_detection</exec_depend>
  <exec_depend>posefinder</exec_depend>
  <exec_depend>carolo_slam</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>rospkg</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>sensor_msgs</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
