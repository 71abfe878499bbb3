#!/usr/bin/env bash
# Linea's one entry point on a fresh Debian 12 machine (as root, or with sudo):
#   ./setup.sh run    install what is missing, build, open the example jump playing (or: run FILE.linea)
#   ./setup.sh test   install what is missing, build, run the whole test suite (GUI tests under Xvfb)
#   ./setup.sh build  install and build only
#   ./setup.sh sanitize  clang ASan + UBSan build (build-asan): the whole test suite and a leak
#                        check of linea-cli solve / export; any sanitizer report fails
#   ./setup.sh fuzz      the libFuzzer targets (same build), FUZZ_SECONDS each (default 60)
# Environment: BUILD_DIR (default build), SAN_BUILD_DIR (default build-asan),
# LINEA_SKIP_APT=1 to skip package checks, LINEA_NODE_DIR (default ~/.cache/linea/node) for the
# npm packages of tests/readers/package.json (three.js), kept outside the repository.
set -euo pipefail
cd "$(dirname "$0")"
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}
# ccache keys on paths: a base dir lets a fresh clone (CI) reuse the objects of an earlier build.
export CCACHE_BASEDIR="$PWD"
# ...and not the working directory, which ccache hashes by default when compiling with -g.
export CCACHE_NOHASHDIR=1

BUILD_PACKAGES=(build-essential cmake ninja-build ccache pkg-config
  qt6-base-dev libqt6opengl6-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools qt6-translations-l10n
  libeigen3-dev libassimp-dev nlohmann-json3-dev catch2 libgl1-mesa-dri fonts-dejavu-core)
TEST_PACKAGES=(xvfb xauth assimp-testmodels assimp-utils blender python3-numpy)
RUN_PACKAGES=(xvfb xauth)
# clang 14 with its sanitizer and libFuzzer runtimes; llvm for llvm-symbolizer (readable reports).
SANITIZE_PACKAGES=(clang libclang-rt-14-dev llvm)
SAN_BUILD_DIR=${SAN_BUILD_DIR:-build-asan}
FUZZ_TARGETS=(project bvh import stroke)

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

# Readers we did not write, for the export tests (tests/readers/three_check.mjs): three.js' own
# BVHLoader and FBXLoader, run by Node. Debian's nodejs and npm when there is no node or npm (a
# machine with another Node, e.g. NodeSource's, which bundles npm, keeps it: Debian's npm would
# conflict with it). The npm install lives outside the repository and is skipped when the
# installed package.json is already this one. Failing here only warns: the tests then say they
# skipped their three.js checks.
NODE_DIR=${LINEA_NODE_DIR:-$HOME/.cache/linea/node}
install_node_readers() {
  local packages=()
  command -v node >/dev/null 2>&1 || packages+=(nodejs)
  command -v npm >/dev/null 2>&1 || packages+=(npm)
  [ ${#packages[@]} -eq 0 ] || install_missing "${packages[@]}" || true
  if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    echo "setup: warning: no node/npm; the three.js reader tests will be skipped" >&2
    return 0
  fi
  if cmp -s tests/readers/package.json "$NODE_DIR/package.json" &&
      [ -f "$NODE_DIR/node_modules/three/examples/jsm/loaders/BVHLoader.js" ]; then
    return 0
  fi
  echo "setup: installing three.js for the reader tests into $NODE_DIR"
  mkdir -p "$NODE_DIR"
  cp tests/readers/package.json "$NODE_DIR/package.json"
  if ! (cd "$NODE_DIR" && npm install --no-audit --no-fund --no-package-lock --loglevel=error); then
    rm -f "$NODE_DIR/package.json" # so the next run tries again
    echo "setup: warning: npm install failed; the three.js reader tests will be skipped" >&2
  fi
}

build() {
  if [ ! -f "$BUILD_DIR/build.ninja" ]; then
    cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
  fi
  cmake --build "$BUILD_DIR" -j "$JOBS"
}

# Runs "$@" with DISPLAY set to a private Xvfb, stopped afterwards. GUI tests need a real X
# server: QOpenGLWidget crashes on the offscreen platform. Not `xvfb-run -a`: it picks a display
# number by looking for lock files, so two runs started together (a CI run beside a developer's
# tests) can pick the same number, and the first to finish kills the other's server mid-run
# ("could not connect to display :100"). -displayfd lets the server itself claim a free number.
# -noreset: an X server resets when its last client leaves, and a test process connecting during
# that reset fails the same way; with ctest -j, moments with no client at all are common.
# -ac: no X access control, so a burst of GUI test processes never trips over an auth cookie.
with_xvfb() {
  local fifo pid display rc=0
  fifo=$(mktemp -u)
  mkfifo "$fifo"
  Xvfb -displayfd 3 -screen 0 1600x1000x24 -ac -noreset -nolisten tcp 3>"$fifo" >/dev/null 2>&1 &
  pid=$!
  display=$(timeout 30 head -n 1 "$fifo" || true)
  rm -f "$fifo"
  if [ -z "$display" ]; then
    kill "$pid" 2>/dev/null || true
    echo "setup: Xvfb did not start (no display number within 30 s)" >&2
    return 1
  fi
  DISPLAY=":$display" "$@" || rc=$?
  kill "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  return "$rc"
}

run_tests() {
  LINEA_NODE_DIR="$NODE_DIR" with_xvfb ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" --timeout 900
}

# Sanitizer runtime options for everything started below (tests, linea-cli, fuzzers, and the
# test discovery the build itself runs). docs/robustness.md explains the suppressions.
sanitizer_env() {
  export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:check_initialization_order=1:print_summary=1"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:report_error_type=1"
  export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
  export ASAN_SYMBOLIZER_PATH=${ASAN_SYMBOLIZER_PATH:-$(command -v llvm-symbolizer || true)}
}

build_sanitized() {
  sanitizer_env
  if [ ! -f "$SAN_BUILD_DIR/build.ninja" ]; then
    # One clang build serves both jobs: ASan + UBSan everywhere, libFuzzer's coverage hooks too.
    CC=clang CXX=clang++ cmake -S . -B "$SAN_BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DLINEA_SANITIZE=ON -DLINEA_FUZZ=ON
  fi
  cmake --build "$SAN_BUILD_DIR" -j "$JOBS" "$@"
}

run_sanitized_tests() {
  # Blender's tests are left out: Blender is a separate, uninstrumented process, and what of
  # ours they exercise (the BVH/FBX/GLB writers) runs under the sanitizers in the Assimp
  # read-back tests; Blender's start-up alone would add minutes.
  local xvfb=(with_xvfb)
  local ctest=(ctest --test-dir "$SAN_BUILD_DIR" --output-on-failure -j "$JOBS" --timeout 1800)
  # Also left out, by name: a memory budget (the 2,000-keyframe load/save's peak resident
  # memory, which ASan's shadow memory and quarantine inflate).
  local timing="2,000 keyframes of 5 strokes"
  # And the foreign-reader checks (three.js, the Maya script): Node and python3 are the point
  # there; the writers they read run sanitized in the round-trip and Assimp tests.
  local readers="three.js|Maya import script"
  # And the test that makes Assimp crash on purpose in linea-import: under ASan the child's SEGV
  # becomes a sanitizer report (exit 1), which childprocess.cpp turns into an abort by design.
  local crash="a rig file that crashes Assimp"
  "${xvfb[@]}" "${ctest[@]}" -E "Blender|^gui:|$timing|$readers|$crash"
  # GUI tests with Mesa's llvmpipe preloaded: libGL unloads the driver at exit, and its live state
  # would then be reported as leaked with no module to name (tests/sanitizers/lsan.supp).
  local dri
  dri=$(ls /usr/lib/*/dri/swrast_dri.so 2>/dev/null | head -n 1 || true)
  # GUI tests that import a rig run here too: the import is the linea-import program, started
  # with posix_spawn (no fork of this multi-threaded process, whose ASan allocator a forked child
  # could find locked: CI of 61042b0). docs/robustness.md.
  "${xvfb[@]}" env LD_PRELOAD="$dri" "${ctest[@]}" -R "^gui:" -E "Blender|$crash"
}

# LeakSanitizer over the CLI on an example project: solve it, then export it in every format.
leak_check() {
  local example=tests/data/two_keyframes.linea
  for candidate in resources/examples/*.linea; do
    [ -f "$candidate" ] && example=$candidate && break
  done
  local out cli="$SAN_BUILD_DIR/app/linea-cli"
  out=$(mktemp -d)
  echo "setup: leak check of linea-cli solve / export on $example"
  "$cli" solve "$example" -o "$out/solved.linea" >/dev/null
  for ext in bvh fbx glb; do
    "$cli" export "$out/solved.linea" -o "$out/take.$ext" >/dev/null
  done
  rm -rf "$out"
  echo "setup: leak check passed"
}

# Each target for FUZZ_SECONDS from tests/fuzz/corpus/<name>; new inputs go to a scratch folder,
# so the committed seeds stay as they are. A crash prints the input as hex, to add it to the
# corpus and to a regression test in tests/core.
# True when the input is not ours to fix: replayed, it crashes with a libassimp frame and no frame
# of ours above the harness's call, or it does not crash at all (fork mode sometimes leaves an
# empty input). A frame is ours when it names linea:: or a source line in our tree; the
# sanitizer's interceptors (strncmp, memcpy: frames in the fuzz binary with no source line, called
# by Assimp, as in CI on 2026-12-16) are not.
assimp_only_crash() {
  local out frames
  out=$("$1" -detect_leaks=0 "$2" 2>&1) && return 0
  frames=$(printf '%s\n' "$out" |
    awk '/^ *#[0-9]+ / { if ($0 ~ /importCharacterFromMemory|LLVMFuzzerTestOneInput/) exit; print }')
  printf '%s\n' "$frames" | grep -q "libassimp" &&
    ! printf '%s\n' "$frames" | grep -qE " in linea::|/(core|widgets|app|tests)/[^ ]*\.(cpp|h):[0-9]+"
}

run_fuzzers() {
  local seconds=${FUZZ_SECONDS:-60} scratch status=0
  scratch=$(mktemp -d)
  for name in "${FUZZ_TARGETS[@]}"; do
    mkdir -p "$scratch/$name"
    local extra=()
    # Assimp's own parsers leak on malformed input (its .x parser within a minute), in a library
    # we cannot fix and without symbols to suppress narrowly; memory errors still fail the run,
    # and our import path's leaks are checked by the sanitized test suite.
    # Assimp 5.2.5 also segfaults on some mutated inputs (null reads inside the library, no frame
    # of ours; its glTF2 importer within ~5,000 runs whatever the seed: seen 2026-12-15 and
    # 2026-12-16). So the import target fuzzes in fork mode and carries on past crashes; each
    # crash input is then replayed and fails the run only when a frame of ours is above Assimp's
    # on the crashing stack (assimp_only_crash).
    [ "$name" = import ] && extra=(-detect_leaks=0 -fork=1 -ignore_crashes=1)
    # Dictionaries: the format's words and deep nesting, so mutations reach past the tokenizer.
    [ -f "tests/fuzz/$name.dict" ] && extra+=(-dict="tests/fuzz/$name.dict")
    echo "setup: fuzzing $name for ${seconds} s"
    local ok=1
    "$SAN_BUILD_DIR/tests/fuzz_$name" -max_total_time="$seconds" -rss_limit_mb=2560 -timeout=30 \
        -max_len=16384 -print_final_stats=1 -artifact_prefix="$scratch/$name-" "${extra[@]}" \
        "$scratch/$name" "tests/fuzz/corpus/$name" >"$scratch/$name.log" 2>&1 || ok=0
    # Fork mode (import) goes on past crashes (its exit status may or may not say so): every
    # input it left is judged here. Assimp's own crashes are set aside; anything else (a crash
    # with a frame of ours, an out-of-memory, a timeout) fails.
    if [ "$name" = import ]; then
      ok=1
      for crash in "$scratch/$name"-*; do
        [ -f "$crash" ] || continue
        if [[ "$(basename "$crash")" == "$name"-crash-* ]] &&
            assimp_only_crash "$SAN_BUILD_DIR/tests/fuzz_$name" "$crash"; then
          echo "setup: fuzz_$name: $(basename "$crash") crashes inside Assimp only (or not again), set aside"
          rm -f "$crash"
        else
          ok=0
        fi
      done
    fi
    if [ "$ok" = 1 ]; then
      grep -E "^(Done|stat::number_of_executed_units|stat::peak_rss_mb)|oom/timeout/crash" "$scratch/$name.log" | tail -n 4 || true
    else
      status=1
      tail -n 60 "$scratch/$name.log"
      for crash in "$scratch/$name"-*; do
        [ -f "$crash" ] || continue
        echo "setup: fuzz_$name failed on $crash (base64, whole):"
        base64 -w 0 "$crash" || true
        echo
        "$SAN_BUILD_DIR/tests/fuzz_$name" -detect_leaks=0 "$crash" 2>&1 | grep -E "ERROR|^ *#[0-9]+ " | head -n 25 || true
      done
    fi
  done
  rm -rf "$scratch"
  return $status
}

run_app() {
  local args=("$@")
  # With no arguments, the first impression: the example jump, playing.
  [ ${#args[@]} -eq 0 ] && args=(resources/examples/jump.linea --play)
  if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    exec "$BUILD_DIR/app/linea" "${args[@]}"
  fi
  echo "setup: no display; starting a virtual one (Xvfb :99). Connect a VNC viewer or set DISPLAY to see it."
  exec xvfb-run -n 99 -s "-screen 0 1600x1000x24 -noreset" "$BUILD_DIR/app/linea" "${args[@]}"
}

case "${1:-run}" in
  run)   shift || true; install_missing "${BUILD_PACKAGES[@]}" "${RUN_PACKAGES[@]}"; build; run_app "$@" ;;
  test)  install_missing "${BUILD_PACKAGES[@]}" "${TEST_PACKAGES[@]}"; install_node_readers; build; run_tests ;;
  build) install_missing "${BUILD_PACKAGES[@]}"; build ;;
  sanitize)
    install_missing "${BUILD_PACKAGES[@]}" "${TEST_PACKAGES[@]}" "${SANITIZE_PACKAGES[@]}"
    build_sanitized; run_sanitized_tests; leak_check ;;
  fuzz)
    install_missing "${BUILD_PACKAGES[@]}" "${SANITIZE_PACKAGES[@]}"
    build_sanitized --target "${FUZZ_TARGETS[@]/#/fuzz_}"; sanitizer_env; run_fuzzers ;;
  *) echo "usage: ./setup.sh run|test|build|sanitize|fuzz" >&2; exit 2 ;;
esac
