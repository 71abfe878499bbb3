#!/usr/bin/env bash
# Linea's one entry point on a fresh Debian 12 machine (as root, or with sudo):
#   ./setup.sh run    install what is missing, build, open the app
#   ./setup.sh test   install what is missing, build, run the whole test suite (GUI tests under Xvfb)
#   ./setup.sh build  install and build only
# Environment: BUILD_DIR (default build), LINEA_SKIP_APT=1 to skip package checks.
set -euo pipefail
cd "$(dirname "$0")"
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}
# ccache keys on paths: a base dir lets a fresh clone (CI) reuse the objects of an earlier build.
export CCACHE_BASEDIR="$PWD"

BUILD_PACKAGES=(build-essential cmake ninja-build ccache pkg-config
  qt6-base-dev libqt6opengl6-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools qt6-translations-l10n
  libeigen3-dev libassimp-dev nlohmann-json3-dev catch2 libgl1-mesa-dri fonts-dejavu-core)
TEST_PACKAGES=(xvfb xauth assimp-testmodels assimp-utils blender python3-numpy)
RUN_PACKAGES=(xvfb xauth)

as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

install_missing() {
  [ "${LINEA_SKIP_APT:-0}" = 1 ] && return 0
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "setup: installing ${missing[*]}"
  as_root apt-get update -q
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -q --no-install-recommends "${missing[@]}"
}

build() {
  if [ ! -f "$BUILD_DIR/build.ninja" ]; then
    cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
  fi
  cmake --build "$BUILD_DIR" -j "$JOBS"
}

run_tests() {
  # GUI tests need a real X server: QOpenGLWidget crashes on the offscreen platform.
  # -ac: no X access control, so a burst of GUI test processes never trips over the auth cookie.
  xvfb-run -a -s "-screen 0 1600x1000x24 -ac -nolisten tcp" \
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" --timeout 900
}

run_app() {
  local args=("$@")
  if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    exec "$BUILD_DIR/app/linea" "${args[@]}"
  fi
  echo "setup: no display; starting a virtual one (Xvfb :99). Connect a VNC viewer or set DISPLAY to see it."
  exec xvfb-run -n 99 -s "-screen 0 1600x1000x24" "$BUILD_DIR/app/linea" "${args[@]}"
}

case "${1:-run}" in
  run)   shift || true; install_missing "${BUILD_PACKAGES[@]}" "${RUN_PACKAGES[@]}"; build; run_app "$@" ;;
  test)  install_missing "${BUILD_PACKAGES[@]}" "${TEST_PACKAGES[@]}"; build; run_tests ;;
  build) install_missing "${BUILD_PACKAGES[@]}"; build ;;
  *) echo "usage: ./setup.sh run|test|build" >&2; exit 2 ;;
esac
