#!/usr/bin/env bash
# scripts/build.sh [BUILD_DIR [extra cmake arguments...]]: configure and build. Configures when
# the folder has no cache yet, and afresh (cmake --fresh: the cache is rebuilt from these
# arguments alone, so an option left out goes back to its default) whenever the extra arguments
# differ from those of the last configure that succeeded (kept in BUILD_DIR/orbit-configure-args).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
dir=${1:-"$root/build"}
shift || true
wanted=$(printf '%s\n' -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@")
record="$dir/orbit-configure-args"
if [[ ! -f "$dir/CMakeCache.txt" || ! -f "$record" || "$(cat "$record")" != "$wanted" ]]; then
  fresh=()
  if [[ -f "$dir/CMakeCache.txt" ]]; then
    echo "build.sh: the configure arguments are not those of $dir's last configure; configuring afresh"
    fresh=(--fresh)
  fi
  rm -f "$record"  # written again only when this configure succeeds
  cmake "${fresh[@]}" -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
  printf '%s\n' "$wanted" > "$record"
fi
cmake --build "$dir" -j "$(nproc)"
