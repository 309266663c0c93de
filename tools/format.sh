#!/usr/bin/env bash
# Applies the workspace's .clang-format to every C++ file under src/ (or to the paths given).
set -euo pipefail
ws="$(cd "$(dirname "$0")/.." && pwd)"
cd "$ws"
if [ $# -gt 0 ]; then files=("$@"); else mapfile -t files < <(git ls-files 'src/*.cpp' 'src/*.h' 'src/*.hpp'); fi
clang-format -i --style=file "${files[@]}"
