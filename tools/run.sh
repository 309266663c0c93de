#!/usr/bin/env bash
# Runs a command inside the workspace's run environment (devel space + .venv).
set -eo pipefail
ws="$(cd "$(dirname "$0")/.." && pwd)"
# shellcheck disable=SC1091
source "$ws/tools/env.sh" run
exec "$@"
