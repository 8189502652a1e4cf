#!/usr/bin/env bash
# The whole test suite: set up, build, run every CTest label; then the same suite again in the
# sanitizer build (AddressSanitizer + UndefinedBehaviorSanitizer, built with clang), which also
# runs each libFuzzer target for ORBIT_FUZZ_SECONDS (label fuzz). Exits non-zero on any failure.
# ORBIT_MESA=backports runs it all on Mesa 25's lavapipe from bookworm-backports (setup.sh
# installs it beside the system's Mesa when asked so).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
if [[ ${ORBIT_MESA:-system} == backports ]]; then
  export VK_DRIVER_FILES=${ORBIT_MESA_PREFIX:-/opt/orbit-mesa-backports}/lvp_icd.json
fi
jobs=$(nproc)

echo "== build (RelWithDebInfo)"
bash "$root/scripts/build.sh" "$root/build"
echo "== build (ORBIT_SANITIZE=ON, clang, with the fuzz targets)"
bash "$root/scripts/build.sh" "$root/build-sanitize" -DORBIT_SANITIZE=ON -DORBIT_BUILD_BENCH=OFF \
  -DCMAKE_CXX_COMPILER=clang++

status=0
echo "== device: $(XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp} "$root/build/bin/orbit" devices 2>/dev/null | sed -n 2p)"
echo "== tests"
ctest --test-dir "$root/build" -j "$jobs" --output-on-failure || status=1
echo "== tests under sanitizers"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/build-sanitize" -j "$jobs" --output-on-failure || status=1
exit $status
