#!/usr/bin/env bash
# The student kit, end to end: exports it with scripts/make-kit.sh from this build (which already has
# the reference built, so the export builds nothing), checks that nothing of the solution is inside
# and that the check can fail, then unpacks the archive elsewhere and does what a student does on a
# fresh machine: builds from scratch and runs every command of the kit's README and of the handout
# (tests/handout_commands.sh, the window under Xvfb), grades the untouched skeleton (zero on every
# check, "not implemented yet") and grades the reference's two files copied in (full marks); then
# runs the CI templates in it as their platforms do (tests/kit/test_ci_templates.sh).
#   tests/kit/test_kit.sh SOURCE_DIR BUILD_DIR
# Prints the kit's size and the export time. Its temporary folder is removed when it passed, and kept
# (its path printed) when it did not. The unpacked and built kit stays in BUILD_DIR/student-kit,
# where the test student_kit_corpus (tests/kit/test_kit_corpus.sh) grades the corpus with it.
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: tests/kit/test_kit.sh SOURCE_DIR BUILD_DIR" >&2
  exit 2
fi
source_dir=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
check=$source_dir/tests/kit/check_kit_contents.sh
test_started=$SECONDS
out=$(mktemp -d "${TMPDIR:-/tmp}/skinning-kit-export.XXXXXX")
unpacked=$build/student-kit
rm -rf "$unpacked"
mkdir -m 700 "$unpacked"
trap 'echo "test_kit: failed; left for a look: $out $unpacked"' EXIT
fail() {
  echo "test_kit: $*"
  exit 1
}

echo "== export: scripts/make-kit.sh $out"
started=$(date +%s%N)
SKINNING_KIT_BUILD=$build bash "$source_dir/scripts/make-kit.sh" "$out" >"$out/make-kit.log" 2>&1 ||
  { cat "$out/make-kit.log"; fail "scripts/make-kit.sh failed"; }
export_ms=$((($(date +%s%N) - started) / 1000000))
cat "$out/make-kit.log"
! grep -q "building the project" "$out/make-kit.log" || fail "the export rebuilt the project instead of using $build"
kit=$out/skinning-kit
archive=$out/skinning-kit.tar.gz

echo "== contents"
bash "$check" "$kit" "$source_dir"
for path in README.md CMakeLists.txt CMakePresets.json .clang-format .gitignore scripts/install-deps.sh \
  student/stages.cpp student/README.md student/README.ru.md shaders/skinning.vert shaders/skinning_dq.vert \
  grader/config/stage6.json framework/stages.hpp \
  framework/app/main.cpp assets/FORMAT.md assets/human/mesh.bin grader/main.cpp grader/config/default.json \
  grader/golden/public.golden reference-renders/t_0.500.png reference-renders/poses/pose_5.png \
  scripts/ci-grade.sh .github/workflows/grade.yml .gitlab-ci.yml ci/README.md ci/gradescope/setup.sh \
  ci/prairielearn/entrypoint .devcontainer/devcontainer.json .devcontainer/Dockerfile; do
  [ -s "$kit/$path" ] || fail "the kit has no $path"
done
for path in reference tests bench tools slides/slides.tex assets/short_human scripts/main.sh scripts/test.sh \
  student/KIT_README.md .ci .git grader/instructor_only; do
  [ ! -e "$kit/$path" ] || fail "the kit must not have $path"
done
# The golden data is most of what a student downloads: it must stay under 5 MB (issue 20).
golden_bytes=$(stat -c %s "$kit/grader/golden/public.golden")
[ "$golden_bytes" -lt 5000000 ] || fail "grader/golden/public.golden is $golden_bytes bytes: over 5 MB"
echo "   golden data: $golden_bytes bytes"
cmp -s "$kit/README.md" "$source_dir/student/KIT_README.md" || fail "the kit's README.md is not student/KIT_README.md"
diff <(cd "$out" && find skinning-kit | sort) <(tar -tzf "$archive" | sed 's,/$,,' | sort) >/dev/null ||
  fail "$archive does not hold what $kit holds"

echo "== the check fails where it must"
contaminated=$out/contaminated
expect_violation() { # WHAT PATTERN: the check on $contaminated must fail, with a line matching PATTERN
  local log=$out/check-contaminated.log
  if bash "$check" "$contaminated" "$source_dir" >"$log" 2>&1; then
    cat "$log"
    fail "check_kit_contents.sh passed a kit with $1"
  fi
  grep -q -e "$2" "$log" || { cat "$log"; fail "check_kit_contents.sh did not name $1 ($2)"; }
  echo "   caught: $1"
  rm -rf "$contaminated"
}
# Three lines of the solution (choose_poses) pasted into the skeleton, indented otherwise.
cp -a "$kit" "$contaminated"
grep -A4 'std::floor(time)' "$source_dir/reference/stages.cpp" | sed 's/^ */\t/' >>"$contaminated/student/stages.cpp"
expect_violation "3 lines of reference/stages.cpp" "^check_kit_contents: student/stages.cpp:[0-9]*: 3 lines of"
# The reference's shader body, in a file of its own.
cp -a "$kit" "$contaminated"
grep -A3 'vec3 skinned_position' "$source_dir/reference/skinning.vert" >"$contaminated/shaders/solution.glsl"
expect_violation "3 lines of reference/skinning.vert" "^check_kit_contents: shaders/solution.glsl:1: 3 lines of"
# Stage 6's answer pasted into its skeleton.
cp -a "$kit" "$contaminated"
grep -A3 'vec3 skinned_position' "$source_dir/reference/skinning_dq.vert" >>"$contaminated/shaders/skinning_dq.vert"
expect_violation "3 lines of reference/skinning_dq.vert" "^check_kit_contents: shaders/skinning_dq.vert:[0-9]*: 3 lines of"
# The mistake models' code (grader/instructor_only/): the folder itself, a file of it moved into the
# kit's grader, and one of its functions defined elsewhere under its own name.
cp -a "$kit" "$contaminated"
cp -a "$source_dir/grader/instructor_only" "$contaminated/grader/"
expect_violation "grader/instructor_only/" "^check_kit_contents: grader/instructor_only/: the mistake models' code"
cp -a "$kit" "$contaminated"
cp "$source_dir/grader/instructor_only/blend_ways.cpp" "$contaminated/grader/checks/helpers.cpp"
expect_violation "a file of grader/instructor_only/ moved" "^check_kit_contents: grader/checks/helpers.cpp:[0-9]*: 3 lines of"
cp -a "$kit" "$contaminated"
printf 'glm::quat slerp_long_way(const glm::quat& a, const glm::quat& b, float t) {\n    return a;\n}\n' \
  >>"$contaminated/grader/checks/compare.cpp"
expect_violation "a mistake model's function" "^check_kit_contents: grader/checks/compare.cpp:[0-9]*: defines slerp_long_way()"
cp -a "$kit" "$contaminated"
printf 'glm::quat blended(const glm::quat& a, const glm::quat& b, float t) {\n    return glm::slerp(a, b, t);\n}\n' \
  >>"$contaminated/grader/checks/timing.cpp"
expect_violation "a blend in the kit's grader" "^check_kit_contents: grader/checks/timing.cpp:[0-9]*: calls glm::slerp"
# Compiled code under a harmless name: the reference's libstages.so when this build has it.
cp -a "$kit" "$contaminated"
elf=$build/grader/reference/libstages.so
[ -f "$elf" ] || elf=$(command -v true)
cp "$elf" "$contaminated/assets/human/extra.bin"
expect_violation "an ELF file" "^check_kit_contents: assets/human/extra.bin: an ELF file"
# Files of the build or of the instructor: names and strings.
cp -a "$kit" "$contaminated"
cp "$build/compile_commands.json" "$contaminated/grader/"
expect_violation "the build's compile_commands.json" "^check_kit_contents: grader/compile_commands.json:[0-9]*:reference_stages"
cp -a "$kit" "$contaminated"
echo '{"seed": 7}' >"$contaminated/grader/config/hidden.json"
mkdir "$contaminated/tests"
expect_violation "a hidden config" "^check_kit_contents: grader/config/hidden.json: named like"

echo "== unpack into $unpacked, build and run the commands a student is given"
# Where Gradescope would unpack it (autograder/source/), so that the CI templates' test below runs
# Gradescope's setup.sh on this build instead of building a second time.
mkdir -p "$unpacked/autograder/source"
tar -C "$unpacked/autograder/source" -xzf "$archive"
# Made 0700 (as root's home is): the grader, run as root, must grade a kit that other users, its
# children's, cannot enter.
[ "$(stat -c %a "$unpacked")" = 700 ] || fail "$unpacked is not 0700: the kit would not be tested there"
student_kit=$unpacked/autograder/source/skinning-kit
bash "$source_dir/tests/handout_commands.sh" "$student_kit" "$unpacked/logs"

# shellcheck source=tests/kit/unexpected_checks.sh
source "$source_dir/tests/kit/unexpected_checks.sh"
grade() { # OUT EXPECTED_STATUS EXPECTED [OPTIONS...]
  local status=0 out=$1 expected_status=$2 expected=$3
  shift 3
  (cd "$student_kit" && build/default/grader/grade --no-colour --out "$out" "$@") >"$out.log" 2>&1 || status=$?
  if [ "$status" -ne "$expected_status" ] || [ ! -f "$out/report.json" ]; then
    cat "$out.log"
    fail "grade --out $out exited with $status, not $expected_status"
  fi
  local wrong
  wrong=$(unexpected_checks "$out/report.json" "$expected")
  [ -z "$wrong" ] || { cat "$out.log"; fail "$out/report.json, not as expected ($expected):"$'\n'"$wrong"; }
}
echo "== grade the untouched skeleton: 0 points and \"not implemented yet\" on every check"
grade "$unpacked/grade-skeleton" 1 skeleton
echo "== the same with stage 6 (bonus) graded: not implemented yet either"
grade "$unpacked/grade-skeleton-stage6" 1 skeleton --config grader/config/stage6.json
grep -q '"id": "stage6"' "$unpacked/grade-skeleton-stage6/report.json" || fail "stage 6 not graded with grader/config/stage6.json"
echo "== grade the reference's two files copied into the kit: full marks"
cp "$source_dir/reference/stages.cpp" "$student_kit/student/stages.cpp"
cp "$source_dir/reference/skinning.vert" "$student_kit/shaders/skinning.vert"
grade "$unpacked/grade-reference" 0 full
echo "== and the reference's skinning_dq.vert, with stage 6 graded: full marks, 110 of 100"
cp "$source_dir/reference/skinning_dq.vert" "$student_kit/shaders/skinning_dq.vert"
grade "$unpacked/grade-reference-stage6" 0 full --config grader/config/stage6.json
grep -q '"points": 110' "$unpacked/grade-reference-stage6/report.json" || fail "the reference with stage 6: not 110 points"
cp "$kit/shaders/skinning_dq.vert" "$student_kit/shaders/skinning_dq.vert"

echo "== the CI templates, on the reference's stages.cpp with the skeleton's shader (some points)"
cp "$kit/shaders/skinning.vert" "$student_kit/shaders/skinning.vert"
bash "$source_dir/tests/kit/test_ci_templates.sh" "$student_kit" "$out" "$source_dir" "$unpacked/ci"

echo "test_kit: the kit: $(du -sb "$kit" | cut -f1) bytes in $(find "$kit" -type f | wc -l) files," \
  "$(stat -c %s "$archive") bytes packed; exported in $((export_ms / 1000)).$((export_ms % 1000 / 100)) s"
echo "test_kit: top level: $(cd "$kit" && ls -A | tr '\n' ' ')"
trap - EXIT
rm -rf "$out"
echo "test_kit: passed in $((SECONDS - test_started)) s"
