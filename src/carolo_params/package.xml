<?xml version="1.0"?>
<package format="2">
  <name>carolo_params</name>
  <version>0.1.0</version>
  <description>The workspace's one parameter policy: a C++ header (carolo_params/params.h) and a
    Python module (carolo_params) that read parameters with defaults, type and range checks, stop a
    node at start-up with an error naming the parameter, its value and the allowed range, and reject
    a bad dynamic_reconfigure request while keeping the old values.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>xmlrpcpp</depend>
  <depend>dynamic_reconfigure</depend>
  <exec_depend>rospy</exec_depend>
  <test_depend>python3-pytest</test_depend>
</package>
