#!/usr/bin/env bash
# Installs what the workspace needs on a fresh Debian 12 machine. Idempotent and quick when done:
# apt packages from tools/apt-packages.txt, then the .venv with the pins of tools/requirements.txt.
set -euo pipefail
ws="$(cd "$(dirname "$0")/.." && pwd)"
cd "$ws"

mapfile -t wanted < <(grep -v '^\s*#' tools/apt-packages.txt | sed 's/\s.*//' | grep -v '^$')
missing=()
for pkg in "${wanted[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "bootstrap: installing ${#missing[@]} Debian packages: ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

req_hash=$(sha256sum tools/requirements.txt | cut -d' ' -f1)
stamp=.venv/.requirements.sha256
if [ ! -x .venv/bin/python ] || [ "$(cat "$stamp" 2>/dev/null)" != "$req_hash" ]; then
  echo "bootstrap: creating .venv from /usr/bin/python3 with system site packages"
  [ -x .venv/bin/python ] || /usr/bin/python3 -m venv --system-site-packages .venv
  .venv/bin/python -m pip install -q --disable-pip-version-check -r tools/requirements.txt
  echo "$req_hash" > "$stamp"
fi
