#!/usr/bin/env bash
# The CI and course-platform integrations (ci/README.md), each run as its platform runs it, in a
# built student kit, with the platform's environment stood in for:
#   GitHub Actions: the workflow's grading step, with GITHUB_ACTIONS, GITHUB_OUTPUT, GITHUB_ENV and
#     GITHUB_STEP_SUMMARY pointed at temporary files; then its runners decoded as GitHub
#     Classroom's reporter decodes them, and its two totals (the log's, the notice's) compared.
#   GitLab CI: the job's script, with GITLAB_CI; the coverage regex applied to its log as GitLab
#     applies it; the JUnit report where the template says.
#   Gradescope: the autograder zip's kit compared with the kit exported, its setup.sh and
#     run_autograder put into a stand-in for /autograder whose source/skinning-kit is KIT, setup.sh
#     run there (KIT is built already, so its build only checks that; a build from scratch is
#     what test_kit.sh did in KIT), run_autograder run on a submission in a folder of its own;
#     results.json field by field; the report in Russian; a submission without skinning.vert.
#   PrairieLearn: the entrypoint on a stand-in /grade job folder; results.json with its pictures;
#     a submission without skinning.vert, which is not gradable.
# The templates are read with a YAML parser and checked against the actions and inputs they use
# (tests/kit/check_ci_files.py), and the checks are shown to fail on broken copies.
#   tests/kit/test_ci_templates.sh KIT EXPORT_DIR SOURCE_DIR WORK
# KIT: an unpacked kit, built (build/default), at AUTOGRADER/source/skinning-kit, where Gradescope
# unpacks it; its working tree holds the submission to grade. EXPORT_DIR: what scripts/make-kit.sh
# wrote (skinning-kit/, gradescope-autograder.zip).
set -euo pipefail
kit=$(cd "$1" && pwd)
export_dir=$(cd "$2" && pwd)
source_dir=$(cd "$3" && pwd)
work=$4
zip=$export_dir/gradescope-autograder.zip
gs=$(cd "$kit/../.." && pwd)
[ "$(basename "$(dirname "$kit")")" = source ] || { echo "test_ci_templates: $kit is not in a folder source/"; exit 2; }
check="python3 $source_dir/tests/kit/check_ci_files.py"
fail() {
  echo "test_ci_templates: $*"
  exit 1
}
rm -rf "$work"
mkdir -p "$work"

echo "== the templates, read as the platforms read them"
$check workflow "$kit/.github/workflows/grade.yml"
$check gitlab "$kit/.gitlab-ci.yml"
cmp -s "$kit/.github/workflows/grade.yml" "$source_dir/ci/github/grade.yml" || fail "the kit's workflow is not ci/github/grade.yml"
cmp -s "$kit/.gitlab-ci.yml" "$source_dir/ci/gitlab-ci.yml" || fail "the kit's .gitlab-ci.yml is not ci/gitlab-ci.yml"
broken=$work/broken.yml
sed 's/outputs.runners/outputs.result/' "$source_dir/ci/github/grade.yml" >"$broken"
! $check workflow "$broken" >/dev/null || fail "check_ci_files.py passed a reporter reading no runners"
sed 's/retention-days/keep-days/' "$source_dir/ci/github/grade.yml" >"$broken"
! $check workflow "$broken" >/dev/null || fail "check_ci_files.py passed an input upload-artifact has not"
sed 's/when: always/when: on_success/' "$source_dir/ci/gitlab-ci.yml" >"$broken"
! $check gitlab "$broken" >/dev/null || fail "check_ci_files.py passed artifacts lost on failure"

echo "== GitHub Actions: the grading step"
gh=$work/github
mkdir -p "$gh"
: >"$gh/output"
: >"$gh/env"
: >"$gh/summary"
run=$($check github-run "$kit/.github/workflows/grade.yml" grade)
(cd "$kit" && env GITHUB_ACTIONS=true CI=true GITHUB_OUTPUT="$gh/output" GITHUB_ENV="$gh/env" GITHUB_STEP_SUMMARY="$gh/summary" \
  GITHUB_WORKSPACE="$kit" bash -e -c "$run") >"$gh/log" 2>&1 || { cat "$gh/log"; fail "the workflow's grading step failed"; }
$check github-outputs "$gh/output" "$gh/env" "$gh/summary" "$kit/grade-report" ||
  { cat "$gh/output"; fail "GitHub's outputs"; }
grep -q '^SKINNING_SCORE: ' "$gh/log" || fail "no score line in the step's log"
echo "   $(grep '^SKINNING_SCORE: ' "$gh/log")"
# The check on outputs can fail: a result whose scores do not add up.
sed 's/^points=.*/points=999/' "$gh/output" >"$work/output-broken"
! $check github-outputs "$work/output-broken" "$gh/env" "$gh/summary" "$kit/grade-report" >/dev/null ||
  fail "check_ci_files.py passed wrong points"
# ... and the results all in one runner, as before issue 19: the reporter's log then weighs every
# check alike and says other points than its notice (100/150 and 120/150 for a stage 4 failing).
python3 - "$gh/output" "$gh/env" "$work/output-one-runner" "$work/env-one-runner" <<'PYTHON'
import base64, json, sys
output = dict(l.split("=", 1) for l in open(sys.argv[1]).read().split("\n") if l)
env = dict(l.split("=", 1) for l in open(sys.argv[2]).read().split("\n") if l)
results = [json.loads(base64.b64decode(env[r.upper() + "_RESULTS"])) for r in output["runners"].split(",")]
one = {"version": 1, "status": "pass" if all(r["status"] == "pass" for r in results) else "fail",
       "max_score": sum(r["max_score"] for r in results), "tests": [t for r in results for t in r["tests"]]}
output["runners"] = "grade"
open(sys.argv[3], "w").write("".join("%s=%s\n" % kv for kv in output.items()))
open(sys.argv[4], "w").write("GRADE_RESULTS=%s\n" % base64.b64encode(json.dumps(one).encode()).decode())
PYTHON
! $check github-outputs "$work/output-one-runner" "$work/env-one-runner" "$gh/summary" "$kit/grade-report" >/dev/null ||
  fail "check_ci_files.py passed all the checks in one runner"
[ -f "$kit/grade-report/report.html" ] || fail "no report.html for the artifact"

echo "== GitLab CI: the job's script and its coverage"
gl=$work/gitlab
mkdir -p "$gl"
rm -rf "$kit/grade-report"
while IFS= read -r line; do
  (cd "$kit" && env GITLAB_CI=true CI=true CI_PROJECT_DIR="$kit" bash -e -c "$line") >>"$gl/log" 2>&1 ||
    { cat "$gl/log"; fail "the GitLab job's command failed: $line"; }
done < <($check gitlab-script "$kit/.gitlab-ci.yml")
$check gitlab-log "$kit/.gitlab-ci.yml" "$gl/log" "$kit/grade-report"
xmllint --noout "$kit/grade-report/report.xml" || fail "grade-report/report.xml is not XML"

echo "== Gradescope: the autograder zip under a stand-in /autograder ($gs)"
mkdir -p "$work/zip" "$gs/submission/upload" "$gs/results"
unzip -q "$zip" -d "$work/zip"
for f in setup.sh run_autograder; do
  [ -x "$work/zip/$f" ] || fail "the zip has no executable $f at its root"
  cp "$work/zip/$f" "$gs/source/$f"
done
diff -r "$work/zip/skinning-kit" "$export_dir/skinning-kit" >/dev/null || fail "the zip's skinning-kit/ is not the kit"
[ "$(cd "$work/zip" && ls -A | sort | tr '\n' ' ')" = "run_autograder setup.sh skinning-kit " ] ||
  fail "the zip holds more than setup.sh, run_autograder and skinning-kit/"
started=$SECONDS
(cd "$gs/source" && GRADESCOPE_ROOT=$gs bash ./setup.sh) >"$work/setup.log" 2>&1 || { tail -30 "$work/setup.log"; fail "setup.sh failed"; }
echo "   setup.sh in $((SECONDS - started)) s"
cp "$gs/source/run_autograder" "$gs/run_autograder"
# Students upload the two files, possibly in a folder of their own.
cp "$kit/student/stages.cpp" "$kit/shaders/skinning.vert" "$gs/submission/upload/"
gradescope() { # LOG [VAR=VALUE]...
  local log=$1
  shift
  (cd "$gs" && env GRADESCOPE_ROOT="$gs" "$@" ./run_autograder) >"$log" 2>&1 || { cat "$log"; fail "run_autograder failed"; }
}
gradescope "$work/gradescope.log"
$check gradescope "$gs/results/results.json" "$gs/results/grade-report" en
if [ "$(id -u)" -eq 0 ]; then
  grep -q "an unprivileged user of its own" "$gs/results/grade-report/report.json" ||
    fail "Gradescope runs the autograder as root: the student's code must run as another user"
fi
gradescope "$work/gradescope-ru.log" GRADER_LANG=ru
$check gradescope "$gs/results/results.json" "$gs/results/grade-report" ru
rm "$gs/submission/upload/skinning.vert"
gradescope "$work/gradescope-missing.log"
$check gradescope-failure "$gs/results/results.json" "skinning.vert"

echo "== PrairieLearn: the entrypoint on a stand-in /grade"
pl=$work/grade
mkdir -p "$pl/student" "$pl/data"
echo '{"params": {}, "submitted_answers": {}}' >"$pl/data/data.json"
cp "$kit/student/stages.cpp" "$kit/shaders/skinning.vert" "$pl/student/"
PRAIRIELEARN_ROOT=$pl "$kit/ci/prairielearn/entrypoint" >"$work/prairielearn.log" 2>&1 ||
  { cat "$work/prairielearn.log"; fail "the entrypoint exited non-zero: PrairieLearn would call it not gradable"; }
$check prairielearn "$pl/results/results.json" "$pl/results/grade-report"
rm -rf "$pl/results" "$pl/student/skinning.vert"
PRAIRIELEARN_ROOT=$pl "$kit/ci/prairielearn/entrypoint" >"$work/prairielearn-missing.log" 2>&1 ||
  fail "the entrypoint must exit 0 on a submission it cannot grade"
$check prairielearn-failure "$pl/results/results.json" "skinning.vert"
echo "test_ci_templates: passed"
