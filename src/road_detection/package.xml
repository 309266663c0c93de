<?xml version="1.0"?>
<package format="2">
  <name>road_detection</name>
  <version>0.1.0</version>
  <description>Lane markings from the camera to tracked road polynomials (carolo_msgs/Road on
    roadDetection/road): edge detection, ground projection from camera_info + tf, line finding and
    odometry-propagated tracking in one process, each stage on its own topic; the thesis's
    road_record_evaluation.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rospy</depend>
  <depend>carolo_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <exec_depend>carolo_course</exec_depend>
  <exec_depend>carolo_params</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>rosbag</exec_depend>  <!-- launch/replay_bag.launch -->
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-yaml</test_depend>
  <test_depend>rosgraph</test_depend>
  <test_depend>carolo_description</test_depend>  <!-- the robot config behind the synthetic camera -->
  <test_depend>carolo_sim</test_depend>
  <test_depend>carolo_testing</test_depend>
  <!-- The tests and the benchmark also load carolo_bringup/config/road_detection.yaml (the deployed
       configuration) by path; not declared: carolo_bringup depends on this package. -->
</package>
