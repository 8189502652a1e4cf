#!/usr/bin/env bash
# Installs what Orbit needs on Debian 12, and nothing when it is all there already (no apt call
# at all then). Idempotent; run as root or through sudo. Called by run.sh and test.sh.
#
# Newer Mesa, only when asked: ORBIT_MESA=backports also installs Mesa 25's lavapipe from
# Debian's bookworm-backports (on the mirror or proxy of the system's own bookworm sources),
# beside the system's Mesa 22.3 and without replacing it: the package is unpacked under
# ORBIT_MESA_PREFIX (default /opt/orbit-mesa-backports) with an ICD file of its own,
# lvp_icd.json, that VK_DRIVER_FILES selects per process (scripts/test.sh does so under
# ORBIT_MESA=backports). It needs nothing newer than Debian 12's libraries. To take a newer
# backport later, remove the folder and run this again.
set -euo pipefail
ORBIT_MESA=${ORBIT_MESA:-system}
ORBIT_MESA_PREFIX=${ORBIT_MESA_PREFIX:-/opt/orbit-mesa-backports}
if [[ $ORBIT_MESA != system && $ORBIT_MESA != backports ]]; then
  echo "setup: ORBIT_MESA must be 'system' or 'backports', not '$ORBIT_MESA'" >&2
  exit 2
fi
sudo=()
if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi

ORBIT_PACKAGES=(
  build-essential cmake ninja-build pkg-config git clang libclang-rt-14-dev
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
  libglm-dev libglfw3-dev libtinyobjloader-dev libtinygltf-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libbenchmark-dev libpng-dev libopenexr-dev libstb-dev libimgui-dev libmeshoptimizer-dev
  libnanoflann-dev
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
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -q
  "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#ORBIT_PACKAGES[@]} packages present"
fi

# The URI of the bookworm main suite in the apt source files given (one-line *.list files and
# deb822 *.sources files; missing ones are skipped): the first enabled `deb` entry with suite
# bookworm and component main. Prints nothing and fails when there is none.
apt_bookworm_uri() {
  local file uri
  for file in "$@"; do
    [[ -f $file ]] || continue
    if [[ $file == *.sources ]]; then
      uri=$(awk "$APT_DEB822_AWK" "$file")
    else
      uri=$(awk "$APT_ONE_LINE_AWK" "$file")
    fi
    if [[ -n $uri ]]; then
      echo "$uri"
      return 0
    fi
  done
  return 1
}

# One-line format: deb [options] URI suite component...
# shellcheck disable=SC2016 # an awk program
APT_ONE_LINE_AWK='
{ sub(/#.*/, "") }
$1 == "deb" {
  line = $0
  sub(/^[ \t]*deb[ \t]+/, "", line)
  if (line ~ /^\[/) sub(/^\[[^]]*\][ \t]*/, "", line)
  n = split(line, word, /[ \t]+/)
  if (word[2] != "bookworm") next
  for (i = 3; i <= n; i++) if (word[i] == "main") { print word[1]; exit }
}'

# deb822 format: stanzas of "Field: value" lines (field names in any case, values continued on
# indented lines, "#" comments), separated by blank lines; "Enabled: no" turns one off.
# shellcheck disable=SC2016 # an awk program
APT_DEB822_AWK='
function has(list, word) { return (" " list " ") ~ (" " word " ") }
function squeeze(text) { gsub(/[ \t]+/, " ", text); sub(/^ /, "", text); sub(/ $/, "", text); return text }
function stanza_end() {
  if (has(f["types"], "deb") && has(f["suites"], "bookworm") && has(f["components"], "main") &&
      tolower(f["enabled"]) != "no" && split(f["uris"], uri, " ") > 0) { print uri[1]; done = 1; exit }
  split("", f)
}
/^#/ { next }
/^[ \t]*$/ { stanza_end(); next }
/^[ \t]/ { f[field] = f[field] " " squeeze($0); next }
{ field = tolower(substr($0, 1, index($0, ":") - 1)); f[field] = squeeze(substr($0, index($0, ":") + 1)) }
END { if (!done) stanza_end() }'

# Mesa's lavapipe from bookworm-backports, unpacked beside the system's (see the top).
install_backports_lavapipe() {
  local icd="$ORBIT_MESA_PREFIX/lvp_icd.json"
  if [[ -f $icd ]]; then
    echo "setup: backports lavapipe present ($(cat "$ORBIT_MESA_PREFIX/VERSION")): VK_DRIVER_FILES=$icd"
    return
  fi
  local sources=/etc/apt/sources.list.d/orbit-bookworm-backports.sources
  if [[ ! -f $sources ]]; then
    # The backports come from the mirror or proxy of the system's own bookworm sources.
    local mirror
    if ! mirror=$(apt_bookworm_uri /etc/apt/sources.list /etc/apt/sources.list.d/*.list \
      /etc/apt/sources.list.d/*.sources); then
      echo "setup: no bookworm main suite in the system's apt sources to take the backports' mirror from" >&2
      exit 1
    fi
    # Backports are pinned below the release (priority 100): adding the suite upgrades nothing.
    printf '%s\n' 'Types: deb' "URIs: $mirror" 'Suites: bookworm-backports' \
      'Components: main' 'Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg' |
      "${sudo[@]}" tee "$sources" >/dev/null
  fi
  local work
  work=$(mktemp -d)
  trap 'rm -rf "$work"' RETURN
  # Downloaded as the calling user (apt's _apt user cannot write a private temporary folder);
  # the package lists are refreshed first when the suite is not known yet, or was not fetched.
  local download=(apt-get download -q -o APT::Sandbox::User="$(id -un)" -t bookworm-backports mesa-vulkan-drivers)
  if ! (cd "$work" && "${download[@]}" 2>/dev/null); then
    "${sudo[@]}" apt-get update -q
    (cd "$work" && "${download[@]}")
  fi
  local deb=("$work"/mesa-vulkan-drivers_*.deb)
  local version
  version=$(dpkg-deb -f "${deb[0]}" Version)
  "${sudo[@]}" mkdir -p "$ORBIT_MESA_PREFIX"
  "${sudo[@]}" dpkg-deb -x "${deb[0]}" "$ORBIT_MESA_PREFIX"
  local lib manifest
  lib="$ORBIT_MESA_PREFIX/usr/lib/$(dpkg-architecture -qDEB_HOST_MULTIARCH)/libvulkan_lvp.so"
  manifest=$(ls "$ORBIT_MESA_PREFIX"/usr/share/vulkan/icd.d/lvp_icd*.json | head -n 1)
  if [[ ! -f $lib || -z $manifest ]]; then
    echo "setup: the backports package has no lavapipe library or ICD manifest where expected ($lib)" >&2
    exit 1
  fi
  if ldd "$lib" | grep -q 'not found'; then
    echo "setup: backports lavapipe $version needs libraries this system lacks:" \
      "$(ldd "$lib" | grep 'not found' | tr -s ' \n' ' ')" >&2
    exit 1
  fi
  local api
  api=$(sed -n 's/.*"api_version": *"\([^"]*\)".*/\1/p' "$manifest")
  printf '{\n  "file_format_version": "1.0.0",\n  "ICD": {"library_path": "%s", "api_version": "%s"}\n}\n' \
    "$lib" "$api" | "${sudo[@]}" tee "$icd.tmp" >/dev/null
  echo "$version" | "${sudo[@]}" tee "$ORBIT_MESA_PREFIX/VERSION" >/dev/null
  "${sudo[@]}" mv "$icd.tmp" "$icd"
  echo "setup: backports lavapipe $version installed: VK_DRIVER_FILES=$icd"
}

if [[ $ORBIT_MESA == backports ]]; then install_backports_lavapipe; fi
