# Source this file: sets up the workspace environment for building or running.
# Usage: source tools/env.sh [build|run]
# build: /usr/bin first on PATH (Debian's ament-flavoured pluginlib CMake needs /usr/bin/python3).
# run:   the workspace's devel space, then the .venv (pybullet, xacro) ahead of the system.
_ws="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export CAROLO_WS="$_ws"
export PATH="/usr/bin:/bin:$PATH"
export ROS_PYTHON_VERSION=3
export ROS_LOG_DIR="${ROS_LOG_DIR:-$_ws/logs/ros}"
export PYTHONDONTWRITEBYTECODE=1
# The network (README "Network"): the master and every node listen on loopback only. On a robot of
# several machines, CAROLO_ROS_IP names this machine's address on the robot's network instead.
# ROS_HOSTNAME is cleared because rospy prefers it to ROS_IP; the master URI follows ROS_IP unless set.
export ROS_IP="${CAROLO_ROS_IP:-127.0.0.1}"
unset ROS_HOSTNAME
export ROS_MASTER_URI="${ROS_MASTER_URI:-http://$ROS_IP:11311}"
if [ "${1:-run}" = "run" ]; then
  if [ -f "$_ws/devel/setup.bash" ]; then
    # shellcheck disable=SC1091
    source "$_ws/devel/setup.bash"
  fi
  export PATH="$_ws/.venv/bin:$PATH"
  # nodes run by /usr/bin/python3 (catkin's shebangs) see the .venv's packages too
  for _sp in "$_ws"/.venv/lib/python3*/site-packages; do
    [ -d "$_sp" ] && export PYTHONPATH="$PYTHONPATH:$_sp"
  done
fi
unset _ws
