#!/usr/bin/env bash
# Tries every command of the student handout the way a student would: the ```sh blocks of
# student/README.md, line by line and in order, in a fresh copy of the project (so the build in it
# is a student's first build).
#   tests/handout_commands.sh SOURCE_DIR WORK_DIR
# - student/README.ru.md must hold the same commands in the same order;
# - a command that opens the window runs under xvfb-run for a few frames;
# - the grader may exit 1 (some check did not pass: the untouched skeleton's case); any other
#   command must exit 0;
# - afterwards the files the handout promises must be there.
# WORK_DIR is emptied first; the copy and its build are removed when everything passed.
set -euo pipefail
source_dir=$(cd "$1" && pwd)
work=$2

commands() { awk '/^```sh$/ {inside = 1; next} /^```/ {inside = 0} inside && NF && $1 !~ /^#/' "$1"; }
en=$(commands "$source_dir/student/README.md")
ru=$(commands "$source_dir/student/README.ru.md")
if [ -z "$en" ]; then
  echo "student/README.md: no \`\`\`sh block"
  exit 1
fi
if [ "$en" != "$ru" ]; then
  echo "student/README.md and student/README.ru.md give different commands (< English, > Russian):"
  diff <(echo "$en") <(echo "$ru") || true
  exit 1
fi

rm -rf "$work"
mkdir -p "$work/project"
# The project as a student gets it: without build folders, reports or renders of this one.
tar -C "$source_dir" --exclude=./build --exclude=./.git --exclude=./grade-report --exclude=./renders \
  --exclude=./my-submission -cf - . | tar -C "$work/project" -xf -
# The grader, when run as root, starts its children as other users: they must be able to read it.
chmod -R a+rX "$work"
cd "$work/project"

n=0
while IFS= read -r command; do
  n=$((n + 1))
  run=$command
  allowed=" 0 "
  case "$command" in
  build/default/*/skinning_*)
    if ! grep -q -e '--render' -e '--help' -e '--frames' <<<"$command"; then
      run="xvfb-run -a -s '-screen 0 1280x1024x24' $command --frames 5"
    fi
    ;;
  build/default/grader/grade*) allowed=" 0 1 " ;;
  esac
  echo "== $n: $command"
  [ "$run" = "$command" ] || echo "   as: $run"
  log="$work/command_$n.log"
  status=0
  bash -c "$run" </dev/null >"$log" 2>&1 || status=$?
  if [[ "$allowed" != *" $status "* ]]; then
    tail -n 60 "$log"
    echo "== $n: '$command' exited with $status (log: $log)"
    exit 1
  fi
done <<<"$en"

missing=0
for file in build/default/student/skinning_student renders/t_0.500.png renders/reference/t_0.500.png \
  renders/poses/pose_5.png grade-report/report.json grade-report/report.md my-submission/stages.cpp \
  my-submission/skinning.vert; do
  [ -e "$file" ] || { echo "missing after the handout's commands: $file"; missing=1; }
done
grep -q "Stage 1. Static pose" "$work"/command_*.log || { echo "no grader report in the output"; missing=1; }
[ "$missing" -eq 0 ] || exit 1

echo "$n commands of the handout ran"
rm -rf "$work/project"
