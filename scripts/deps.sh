#!/usr/bin/env bash
# Installs the Debian 12 packages ambient needs, only those missing (idempotent).
# Sourced by scripts/demo and scripts/test.
ambient_packages=(
  cmake g++ make pkg-config
  libosmesa6-dev libeigen3-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libimgui-dev libpng-dev libtomlplusplus-dev libcli11-dev libgtest-dev
  fonts-dejavu-core ffmpeg
  libcairo2-dev libfreetype-dev
  poppler-utils libxml2-utils librsvg2-bin
  libglfw3-dev xvfb xauth xdotool imagemagick
  clang libclang-rt-14-dev
  libboost-dev libturbojpeg0-dev chromium nodejs curl
  slurm-wlm munge
)

ambient_install_deps() {
  local missing=() p
  for p in "${ambient_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "ambient: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# the browser tests' node modules (playwright-core only, no browser download: they drive
# Debian's chromium), from tests/browser/package-lock.json; again only when the lock changed.
# npm comes with nodejs on most machines; Debian's npm package only when it is missing.
ambient_install_browser_deps() {
  local dir="$1/tests/browser"
  if ! command -v npm >/dev/null 2>&1; then
    local sudo=""
    [ "$(id -u)" -ne 0 ] && sudo="sudo"
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends npm || return 0
  fi
  [ -f "$dir/node_modules/.package-lock.json" ] && [ "$dir/node_modules/.package-lock.json" -nt "$dir/package-lock.json" ] && return 0
  echo "ambient: npm ci in tests/browser" >&2
  # a failure skips the browser tests on a developer's machine, and stops CI (CI=true)
  (cd "$dir" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error) && return 0
  echo "ambient: npm ci failed in tests/browser; the browser tests will be skipped" >&2
  [ -z "${CI:-}" ]
}

# configure and build into DIR (default build/, Release) with any extra cmake options, using
# every core: ambient_build TOP [DIR [-DOPTION=VALUE...]]
ambient_build() {
  local top="$1" dir="${2:-build}"
  shift $(($# < 2 ? $# : 2))
  cmake -S "$top" -B "$top/$dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  cmake --build "$top/$dir" -j"$(nproc)"
}
