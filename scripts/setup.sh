#!/usr/bin/env bash
# Installs what Orbit needs on Debian 12, and nothing when it is all there already (no apt call
# at all then). Idempotent; run as root or through sudo. Sourced by run.sh and test.sh.
set -euo pipefail

ORBIT_PACKAGES=(
  build-essential cmake ninja-build pkg-config git clang libclang-rt-14-dev
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
  libglm-dev libglfw3-dev libtinyobjloader-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libbenchmark-dev libpng-dev libstb-dev libimgui-dev libmeshoptimizer-dev
  python3 python3-scipy
  parallel colmap xvfb xauth xdotool
)

missing=()
for pkg in "${ORBIT_PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$pkg")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=()
  if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -q
  "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#ORBIT_PACKAGES[@]} packages present"
fi
