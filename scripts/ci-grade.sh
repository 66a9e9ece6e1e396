#!/usr/bin/env bash
# Grades one submission in CI or on a course platform and reports the points where the platform
# shows them. Every integration calls this script (ci/README.md says which file calls it how):
#   scripts/ci-grade.sh [--platform P] [--lang ru|en] [--out DIR] [SUBMISSION]
# P, the platform, by default the one the environment names:
#   github        GitHub Actions and GitHub Classroom (GITHUB_ACTIONS=true): the Markdown report
#                 into $GITHUB_STEP_SUMMARY; for classroom-resources/autograding-grading-reporter,
#                 each runner's base64 result into $GITHUB_ENV as <ID>_RESULTS and their ids into
#                 $GITHUB_OUTPUT as `runners` (grader/report/classroom_results.hpp says why a
#                 runner per check); into $GITHUB_OUTPUT also `points`, `max-points`, `percent`
#                 and `report` (the report folder)
#   gitlab        GitLab CI (GITLAB_CI=true): the line "SKINNING_SCORE: 87.5% (35/40 points)" in the
#                 log for the job's coverage regex; the JUnit report is OUT/report.xml
#   gradescope    reads $GRADESCOPE_ROOT/submission, writes $GRADESCOPE_ROOT/results/results.json
#                 (GRADESCOPE_ROOT: /autograder unless set)
#   prairielearn  reads $PRAIRIELEARN_ROOT/student, writes $PRAIRIELEARN_ROOT/results/results.json
#                 (PRAIRIELEARN_ROOT: /grade unless set)
#   plain         elsewhere: the reports alone
# SUBMISSION: a folder with stages.cpp and skinning.vert (anywhere inside); by default this working
# tree (student/stages.cpp, shaders/skinning.vert), or the platform's folder above.
# OUT: the reports, report.html and its pictures (default: grade-report; on Gradescope and
# PrairieLearn a folder beside results.json).
# --lang: the reports' language; otherwise the locale's (LANG), English where it is not Russian.
# Builds the grader (the default preset, the grader alone) when build/default has none.
# Exit status: 0 when the submission was graded, whatever its points (GitHub's reporter fails the
# job when a check fails); 3 when it could not be graded; 2 for wrong usage. On Gradescope and
# PrairieLearn 0 whenever the results file is written, a failure's too (it holds the reason):
# PrairieLearn calls anything else not gradable and would hide the reason from the student.
set -euo pipefail
kit=$(cd "$(dirname "$0")/.." && pwd)

usage() {
  echo "usage: scripts/ci-grade.sh [--platform github|gitlab|gradescope|prairielearn|plain] [--lang ru|en] [--out DIR] [SUBMISSION]" >&2
  exit 2
}
platform=
lang=()
out=
submission=
while (($#)); do
  case "$1" in
  --platform) (($# >= 2)) || usage; platform=$2; shift 2 ;;
  --lang) (($# >= 2)) || usage; lang=(--lang "$2"); shift 2 ;;
  --out) (($# >= 2)) || usage; out=$2; shift 2 ;;
  -*) usage ;;
  *) [ -z "$submission" ] || usage; submission=$1; shift ;;
  esac
done
if [ -z "$platform" ]; then
  if [ "${GITHUB_ACTIONS:-}" = true ]; then platform=github
  elif [ "${GITLAB_CI:-}" = true ]; then platform=gitlab
  else platform=plain
  fi
fi

results=
case "$platform" in
github | gitlab | plain) out=${out:-grade-report} ;;
gradescope)
  root=${GRADESCOPE_ROOT:-/autograder}
  submission=${submission:-$root/submission}
  results=$root/results/results.json
  out=${out:-$root/results/grade-report} ;;
prairielearn)
  root=${PRAIRIELEARN_ROOT:-/grade}
  submission=${submission:-$root/student}
  results=$root/results/results.json
  out=${out:-$root/results/grade-report} ;;
*) usage ;;
esac
[ -z "$results" ] || mkdir -p "$(dirname "$results")"
mkdir -p "$out"
# The runners for GitHub Classroom's reporter: this run's or the fallback's, never an earlier run's.
classroom=$out/classroom-runners.txt
[ "$platform" != github ] || rm -f "$classroom"

# When not even the grader runs (the build failed), the platform still gets a file saying so.
fallback_results() { # REASON
  case "$platform" in
  gradescope) printf '{"score": 0, "output": "%s", "tests": []}\n' "$1" >"$results" ;;
  prairielearn) printf '{"gradable": false, "message": "%s", "format_errors": ["%s"]}\n' "$1" "$1" >"$results" ;;
  # No maximum is known without the grader: the reporter shows the reason, Classroom no points.
  github) printf 'grading {"version":1,"status":"error","max_score":0,"tests":[{"name":"Grading","status":"error","score":0,"message":"%s","line_no":0}]}\n' "$1" >"$classroom" ;;
  esac
}

status=0
grade=$kit/build/default/grader/grade
if [ ! -x "$grade" ]; then
  echo "ci-grade: building the grader (cmake --preset default, target grade)"
  if ! (cd "$kit" && cmake --preset default >/dev/null && cmake --build --preset default --target grade); then
    fallback_results "The grader could not be built: see the job's log."
    echo "ci-grade: the grader could not be built (above)" >&2
    status=3
  fi
fi

if [ "$status" -eq 0 ]; then
  args=("${lang[@]}" --html --out "$out" --score-line --no-colour)
  [ -z "$submission" ] || args=("$submission" "${args[@]}")
  case "$platform" in
  github) args+=(--classroom "$classroom") ;;
  gradescope) args+=(--gradescope "$results") ;;
  prairielearn) args+=(--prairielearn "$results") ;;
  esac
  # Without SUBMISSION the grader grades the working tree it was built in, wherever it is run from.
  "$grade" "${args[@]}" | tee "$out/grade.log" || status=${PIPESTATUS[0]}
  platform_file=${results:-$classroom}
  if [ "$status" -ge 2 ] && [ ! -s "$platform_file" ]; then
    fallback_results "The grader stopped (exit $status) before writing its results: see the job's log."
  fi
fi

if [ "$platform" = github ]; then
  if [ -n "${GITHUB_STEP_SUMMARY:-}" ] && [ -f "$out/report.md" ]; then
    cat "$out/report.md" >>"$GITHUB_STEP_SUMMARY"
  fi
  if [ -n "${GITHUB_OUTPUT:-}" ]; then
    score=$(sed -n 's/^SKINNING_SCORE: \([0-9.]*\)% (\([0-9.]*\)\/\([0-9.]*\) points)$/\1 \2 \3/p' "$out/grade.log" 2>/dev/null || true)
    read -r percent points max_points <<<"${score:-0 0 0}"
    # The reporter reads runner ID's result from the variable <ID in capitals>_RESULTS; $GITHUB_ENV
    # sets it for the job's later steps, whatever the runners are (two for a check with part of
    # its points), so that the workflow need not list them.
    runners=
    if [ -n "${GITHUB_ENV:-}" ] && [ -f "$classroom" ]; then
      while read -r id result; do
        echo "${id^^}_RESULTS=$(printf '%s' "$result" | base64 -w0)" >>"$GITHUB_ENV"
        runners+=${runners:+,}$id
      done <"$classroom"
    fi
    {
      echo "runners=$runners"
      echo "points=$points"
      echo "max-points=$max_points"
      echo "percent=$percent"
      echo "report=$out"
    } >>"$GITHUB_OUTPUT"
  fi
fi

case "$platform" in
gradescope | prairielearn) exit 0 ;; # the results file says it all, a failure too
*) [ "$status" -ge 2 ] && exit 3 || exit 0 ;;
esac
