<?xml version="1.0"?>
<package format="2">
  <name>carolo_nav_core</name>
  <version>0.1.0</version>
  <description>Plugin interfaces of the Carolo navigator (shaped like nav_core's BaseGlobalPlanner,
    BaseLocalPlanner and RecoveryBehavior) and the plain cost-grid view the planner cores work on.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>geometry_msgs</depend>
  <depend>tf2_ros</depend>
  <test_depend>rosunit</test_depend>
</package>
