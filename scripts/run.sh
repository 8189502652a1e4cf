#!/usr/bin/env bash
# The main job: set up, build, and show what Orbit does. Until offscreen rendering lands that
# is the rotation toolkit: one rotation in every form, and a slerp.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build"
orbit="$root/build/bin/orbit"
set -x
"$orbit" rotation euler:XYZ:30,45,60 --to euler:zyx
"$orbit" slerp quat:1,0,0,0 axis-angle:0,1,0,90 --t 0.25
