#!/usr/bin/env bash
# Builds everything and runs the whole test suite twice: a normal build, then one under
# AddressSanitizer and UndefinedBehaviorSanitizer; then builds the fuzzers (clang) and runs each for a
# few seconds (tests/fuzz). Installs what is missing first.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh --slides  # TeX too: the test suite builds the slides
# The gradings of the tests leave the image service running (grader/README.md): stop it at the end.
trap 'pkill -f "^$PWD/build/[a-z]+/grader/grader_image_service " || true' EXIT
for preset in default asan fuzz; do
  echo "== $preset: build"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  echo "== $preset: test"
  # Mesa's own leaks at context teardown are not ours; everything else LeakSanitizer reports is.
  ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0" \
    ctest --preset "$preset"
done
