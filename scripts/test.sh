#!/usr/bin/env bash
# Builds everything and runs the whole test suite: a normal build with every test, then one under
# AddressSanitizer and UndefinedBehaviorSanitizer with the tests that run the project's code in
# their own process (tests/CMakeLists.txt, label in-process); then builds the fuzzers (clang) and
# runs each for a few seconds (tests/fuzz). Installs what is missing first. Ends with the time of
# each phase and the CPU time the machine spent in it (every process's, so another load shows too):
# a phase that keeps every core busy is shortened only by doing less work.
set -euo pipefail
cd "$(dirname "$0")/.."

phases=()
busy_ticks() { # the machine's CPU time so far, all cores, in clock ticks (/proc/stat: all but idle and iowait)
  awk '$1 == "cpu" { print $2 + $3 + $4 + $7 + $8 }' /proc/stat
}
phase() { # NAME COMMAND...: runs the command, and keeps how long it took and how busy the cores were
  local name=$1 started=$SECONDS busy_before
  busy_before=$(busy_ticks)
  shift
  echo "== $name"
  "$@"
  local wall=$((SECONDS - started)) cpu=$((($(busy_ticks) - busy_before) / $(getconf CLK_TCK)))
  phases+=("$(printf '%-16s %5d s   CPU %5d s (%d cores busy %3d%%)' "$name" "$wall" "$cpu" "$(nproc)" \
    $((wall > 0 ? 100 * cpu / (wall * $(nproc)) : 0)))")
}
quietly() { "$@" >/dev/null; }
print_phases() {
  echo "== time of each phase"
  printf '%s\n' "${phases[@]}"
  if [ "${CMAKE_CXX_COMPILER_LAUNCHER:-}" = ccache ]; then
    echo "== the compiler cache"
    ccache --show-stats | grep -E '^ *(Hits|Misses|Uncacheable)'
  fi
}

phase install scripts/install-deps.sh --slides # TeX too: the test suite builds the slides
# One compiler cache for this run, in the build folder (a fresh clone starts it empty). The kit's
# test builds the kit from its own copy of the sources (tests/kit/test_kit.sh), and the window-only
# test the window program: compiles the default build has just done, which they take from the
# cache. Paths are taken relative to the project (the kit's build lies at the same depth below
# the kit as the project's below the project), and the build folder is not hashed. The locale is
# the tests' own (tests/CMakeLists.txt) from the start: ccache hashes LANG and LC_ALL, so a build
# under another locale than the kit's shares nothing with it.
export LC_ALL=C.UTF-8
if command -v ccache >/dev/null; then
  export CCACHE_DIR=${CCACHE_DIR:-$PWD/build/ccache} CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD} CCACHE_NOHASHDIR=1
  export CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-5G}
  export CMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER:-ccache} CMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER:-ccache}
fi
# The gradings of the tests leave the image service running (grader/README.md): stop it at the end.
trap 'print_phases; pkill -f "^$PWD/build/[a-z]+/grader/grader_image_service " || true' EXIT
for preset in default asan fuzz; do
  phase "$preset: configure" quietly cmake --preset "$preset"
  phase "$preset: build" cmake --build --preset "$preset"
  # Mesa's own leaks at context teardown are not ours; everything else LeakSanitizer reports is.
  ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0" \
    phase "$preset: test" ctest --preset "$preset"
done
