#!/usr/bin/env bash
# Runs a command in the environment of a private build made by tools/build_private.sh NAME.
set -eo pipefail
ws="$(cd "$(dirname "$0")/.." && pwd)"
name="$1"; shift
# shellcheck disable=SC1091
source "$ws/tools/env.sh" build
# shellcheck disable=SC1091
_args=("$@"); set --
source "/tmp/carolo_$name/devel/setup.bash"
set -- "${_args[@]}"
export PATH="$ws/.venv/bin:$PATH"
for sp in "$ws"/.venv/lib/python3*/site-packages; do export PYTHONPATH="$PYTHONPATH:$sp"; done
export ROS_LOG_DIR="/tmp/carolo_$name/ros_logs"
exec "$@"
