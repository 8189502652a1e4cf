#!/usr/bin/env bash
# scripts/build.sh [BUILD_DIR [extra cmake arguments...]]: configure and build. Configures when
# the folder has no cache yet, and again whenever the extra arguments differ from the last
# configure's (kept in BUILD_DIR/orbit-configure-args), so that the build is always what this
# command line asks for.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
dir=${1:-"$root/build"}
shift || true
wanted=$(printf '%s\n' -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@")
record="$dir/orbit-configure-args"
if [[ ! -f "$dir/CMakeCache.txt" || ! -f "$record" || "$(cat "$record")" != "$wanted" ]]; then
  if [[ -f "$dir/CMakeCache.txt" ]]; then
    echo "build.sh: the configure arguments are not those of $dir's last configure; configuring again"
  fi
  cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
  printf '%s\n' "$wanted" > "$record"
fi
cmake --build "$dir" -j "$(nproc)"
