#!/usr/bin/env bash
# The main job: set up, build, and render the built-in default scene offscreen to a PNG, then
# print the PNG's path. Extra arguments go to `orbit render` (e.g. a scene file and --size).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build"
# Mesa prints "XDG_RUNTIME_DIR is invalid" without one; give it a private one.
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
out="$root/build/orbit-default.png"
"$root/build/bin/orbit" render -o "$out" "$@"
echo "$out"
