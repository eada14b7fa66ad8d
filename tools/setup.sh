#!/usr/bin/env bash
# Installs what the project needs from Debian's packages (once; a no-op when everything is there).
set -euo pipefail
packages=(
  cmake g++ make
  libcgal-dev libeigen3-dev liblbfgspp-dev nlohmann-json3-dev pybind11-dev python3-dev
  libgtest-dev libgmock-dev
  python3-numpy python3-pytest python3-matplotlib
  blender xvfb xauth
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
