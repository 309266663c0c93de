#!/usr/bin/env bash
# Builds a subset of packages into a private build/devel pair (for parallel development):
#   tools/build_private.sh NAME pkg1 pkg2 ...   -> /tmp/carolo_NAME/{build,devel}
# then run things with:  tools/run_private.sh NAME <command...>
set -euo pipefail
ws="$(cd "$(dirname "$0")/.." && pwd)"
name="$1"; shift
pkgs="$(IFS=';'; echo "$*")"
root="/tmp/carolo_$name"
mkdir -p "$root"
cd "$ws"
# shellcheck disable=SC1091
source tools/env.sh build
flags=(-DCATKIN_DEVEL_PREFIX="$root/devel" -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3
       -DCATKIN_ENABLE_TESTING=ON -DCATKIN_WHITELIST_PACKAGES="$pkgs")
# both calls take the same flags: catkin_make re-runs cmake with its defaults (the shared devel/) otherwise
catkin_make -j"${CAROLO_JOBS:-2}" --source src --build "$root/build" "${flags[@]}" > "$root/build.log" 2>&1 \
  || { tail -80 "$root/build.log"; exit 1; }
catkin_make -j"${CAROLO_JOBS:-2}" --source src --build "$root/build" "${flags[@]}" tests >> "$root/build.log" 2>&1 \
  || { tail -80 "$root/build.log"; exit 1; }
echo "private build $name ok: $root/devel"
