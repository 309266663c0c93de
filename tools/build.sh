#!/usr/bin/env bash
# catkin build of the workspace against Debian's ROS under /usr (release, with the gtest targets).
set -euo pipefail
ws="$(cd "$(dirname "$0")/.." && pwd)"
cd "$ws"
# shellcheck disable=SC1091
source tools/env.sh build
mkdir -p logs
jobs="${CAROLO_JOBS:-$(nproc)}"
catkin_make -j"$jobs" -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 \
  -DCATKIN_ENABLE_TESTING=ON > logs/build.log 2>&1 || { tail -60 logs/build.log; echo "build failed: see logs/build.log"; exit 1; }
catkin_make -j"$jobs" tests >> logs/build.log 2>&1 || { tail -60 logs/build.log; echo "test build failed: see logs/build.log"; exit 1; }
echo "build: ok (log in logs/build.log)"
