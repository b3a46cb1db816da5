#!/usr/bin/env bash
# Installs what ompl_ext needs on Debian 12 (idempotent: apt runs only if a package is missing). Run as root.
# Extra packages may be named as arguments (scripts/fuzz.sh adds clang and libFuzzer).
set -euo pipefail
packages=(
  g++ cmake make git
  libompl-dev ompl-demos libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libeigen3-dev libgtest-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev
  libfcl-dev libccd-dev liboctomap-dev libyaml-cpp-dev libassimp-dev libtinyxml2-dev liburdfdom-dev
  python3-matplotlib python3-numpy python3-yaml
  "$@"
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y --no-install-recommends "${missing[@]}"
fi
