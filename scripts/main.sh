#!/usr/bin/env bash
# The main job: install what is missing, build, render the reference animation headless at a few
# moments (printing where the PNG files are), then grade the shipped student skeleton and print the
# report. Exits non-zero only when something could not run; a low grade is the expected result for
# the untouched skeleton.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default

out=build/default/renders
echo "== Rendering the reference animation (headless, OSMesa) into $out:"
build/default/reference/skinning_reference --render 0,0.5,1,1.5,2.5,3.25,4.5,5.75 --size 512x512 --out "$out"
build/default/reference/skinning_reference --render-poses --skeleton --size 512x512 --out "$out/poses"

echo "== Grading the student skeleton (student/stages.cpp, shaders/skinning.vert):"
status=0
build/default/grader/grade --out build/default/grade-report || status=$?
# 0: everything passed, 1: some check did not pass (the skeleton's case); 2 and 3: the grader could not run.
if [ "$status" -ge 2 ]; then exit "$status"; fi
