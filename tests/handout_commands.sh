#!/usr/bin/env bash
# Tries every command a student is given the way a student would, in an unpacked student kit
# (scripts/make-kit.sh) not built yet, so that the build in it is a student's first build: the
# ```sh blocks of the kit's README.md (its two commands, given in both of its languages), then
# those of the handout, student/README.md, line by line and in order.
#   tests/handout_commands.sh KIT_DIR LOG_DIR
# - student/README.ru.md must hold the same commands in the same order;
# - a command that opens the window runs under xvfb-run for a few frames;
# - the grader may exit 1 (some check did not pass: the untouched skeleton's case); any other
#   command must exit 0;
# - afterwards the files the handout promises must be there.
# LOG_DIR (emptied first) gets each command's output; the kit stays as the commands left it.
set -euo pipefail
kit=$(cd "$1" && pwd)
work=$2

commands() { awk '/^```sh$/ {inside = 1; next} /^```/ {inside = 0} inside && NF && $1 !~ /^#/' "$1"; }
en=$(commands "$kit/student/README.md")
ru=$(commands "$kit/student/README.ru.md")
readme=$(commands "$kit/README.md" | awk '!seen[$0]++')
if [ -z "$readme" ] || [ "$(commands "$kit/README.md" | wc -l)" -ne $((2 * $(wc -l <<<"$readme"))) ]; then
  echo "README.md of the kit: its English and Russian parts must give the same commands, once each"
  exit 1
fi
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
mkdir -p "$work"
# The grader, when run as root, starts its children as other users: they must be able to read it.
chmod -R a+rX "$kit"
cd "$kit"

n=0
while IFS= read -r command; do
  n=$((n + 1))
  run=$command
  allowed=" 0 "
  case "$command" in
  *build/default/grader/grade*) allowed=" 0 1 " ;;
  *build/default/*/skinning_*)
    # The window program ends the line (alone, or after the build in the kit's README).
    if ! grep -q -e '--render' -e '--help' -e '--frames' <<<"$command"; then
      run="xvfb-run -a -s '-screen 0 1280x1024x24' bash -c $(printf %q "$command --frames 5")"
    fi
    ;;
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
done <<<"$readme"$'\n'"$en"

missing=0
for file in build/default/student/skinning_student renders/t_0.500.png renders/poses/pose_5.png \
  reference-renders/t_0.500.png reference-renders/poses/pose_5.png grade-report/report.json \
  grade-report/report.md my-submission/stages.cpp my-submission/skinning.vert; do
  [ -e "$file" ] || { echo "missing after the handout's commands: $file"; missing=1; }
done
grep -q "Stage 1. Static pose" "$work"/command_*.log || { echo "no grader report in the output"; missing=1; }
[ "$missing" -eq 0 ] || exit 1

echo "$n commands of the kit's README and the handout ran"
