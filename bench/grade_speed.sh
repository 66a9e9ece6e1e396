#!/usr/bin/env bash
# How fast the grader is, on the reference submitted as a student (all checks run to the end):
#   1. grading an already built submission (the compiled stages are cached),
#   2. the loop "edit the student source, regrade" (each edit changes stages.cpp, so it compiles).
# Prints each run and the median of 7; for 1., also without the image service, alternating, and
# as instructors grade (with the hidden checks, grader/config/hidden.json) and as the student kit
# does (public mode, against the golden data).
# Usage: bench/grade_speed.sh [build dir, default build/default]
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${1:-build/default}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp reference/stages.cpp reference/skinning.vert "$work/"

# The grader's options for every run but those below that say otherwise: the public checks alone.
options=(--no-hidden)
run() { # prints the wall-clock seconds of one grading; arguments: settings for its environment
  local start end
  start=$(date +%s.%N)
  env "$@" "$build/grader/grade" "$work" "${options[@]}" --out "$work/report" --no-colour >/dev/null || true
  end=$(date +%s.%N)
  echo "$end - $start" | bc
}
median() { printf '%s\n' "$@" | sort -n | sed -n "$(( ($# + 1) / 2 ))p"; }

run >/dev/null # fills the caches: the compiled stages, the reference's replies, Mesa's shaders
built=()
alone=() # without the image service (grader/README.md), alternating with the runs above
for i in 1 2 3 4 5 6 7; do
  built+=("$(run)")
  alone+=("$(run GRADER_IMAGE_SERVICE=off)")
done
echo "grade, already built submission: ${built[*]}; median $(median "${built[@]}") s"
echo "  the same, no image service:     ${alone[*]}; median $(median "${alone[@]}") s"

[ -e "$build/golden/public.golden" ] || "$build/grader/grade" --write-golden "$build/golden/public.golden" >/dev/null
options=() && run >/dev/null # the hidden checks' caches
hidden=()
public=()
for i in 1 2 3 4 5 6 7; do
  options=() && hidden+=("$(run)")
  options=(--public) && public+=("$(run)")
done
options=(--no-hidden)
echo "  with the hidden checks:         ${hidden[*]}; median $(median "${hidden[@]}") s"
echo "  in public mode (the kit):       ${public[*]}; median $(median "${public[@]}") s"

edited=()
for i in 1 2 3 4 5 6 7; do
  echo "// edit $RANDOM$RANDOM $i" >> "$work/stages.cpp"
  edited+=("$(run)")
done
echo "edit stages.cpp, regrade:        ${edited[*]}; median $(median "${edited[@]}") s"

# A class of 5 already built submissions in one run (--class): seconds per submission.
for s in 1 2 3 4 5; do mkdir -p "$work/class/s$s"; cp reference/stages.cpp reference/skinning.vert "$work/class/s$s/"; done
"$build/grader/grade" "${options[@]}" --class "$work/class" --out "$work/class-report" >/dev/null || true
per=()
for i in 1 2 3 4 5; do
  start=$(date +%s.%N)
  "$build/grader/grade" "${options[@]}" --class "$work/class" --out "$work/class-report" >/dev/null || true
  end=$(date +%s.%N)
  per+=("$(echo "($end - $start) / 5" | bc -l | cut -c1-5)")
done
echo "grade --class, per built submission: ${per[*]}; median $(median "${per[@]}") s"
