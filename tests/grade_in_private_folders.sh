#!/usr/bin/env bash
# Grading as root when no other user may enter the folders around the project, its build, the
# submission, --out and TMPDIR (root's home is 0700, so is every `mktemp -d` folder): the children,
# which run as other users, must still get what they need, and the reports must be those of a
# grading elsewhere, for the reference's files and for a mutant. With bubblewrap turned off, the
# grader must stop at the start (exit code 3) naming the folder in the way, and grade nothing.
#   tests/grade_in_private_folders.sh SOURCE_DIR BUILD_DIR
# The project's folder is hidden in a mount namespace of the test's own: a tmpfs of mode 0700 over
# its parent, the folder bound back under it at the same path. Exit code 77 (skipped) when not
# root or when this machine does not allow that namespace.
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: tests/grade_in_private_folders.sh SOURCE_DIR BUILD_DIR" >&2
  exit 2
fi
source_dir=$(cd "$1" && pwd -P)
build=$(cd "$2" && pwd -P)
grade=$build/grader/grade
if [ "$(id -u)" != 0 ]; then
  echo "skipped: not root (the grader changes the children's user only as root)"
  exit 77
fi
if ! unshare --mount --propagation private true 2>/dev/null; then
  echo "skipped: unshare --mount is not permitted here"
  exit 77
fi
hidden=$(dirname "$source_dir")
if [ "$hidden" = / ]; then
  echo "skipped: the project lies right under /, whose folder cannot be hidden"
  exit 77
fi
case $build/ in
"$hidden"/*) ;;
*)
  echo "skipped: the build ($build) lies outside $hidden"
  exit 77
  ;;
esac

private=$(mktemp -d "${TMPDIR:-/tmp}/skinning-private.XXXXXX") # 0700, like any mktemp -d folder
case $private/ in
"$hidden"/*)
  rmdir "$private"
  echo "skipped: TMPDIR lies in $hidden, which the test hides"
  exit 77
  ;;
esac
trap 'echo "grade_in_private_folders: failed; left for a look: $private"' EXIT
fail() {
  echo "grade_in_private_folders: $*"
  exit 1
}

# submission NAME MUTANT [MARK]: the reference's two files in $private/NAME, with the edits of
# MUTANT (tests/submissions/mutants.json; "-" for none) and a comment MARK that makes it a source
# the grader's cache has not seen, so that this grading compiles it.
submission() {
  mkdir -p "$private/$1"
  cp "$source_dir/reference/stages.cpp" "$source_dir/reference/skinning.vert" "$private/$1/"
  python3 - "$source_dir/tests/submissions/mutants.json" "$2" "$private/$1" <<'EOF'
import json, sys
mutants, name, folder = sys.argv[1:]
if name != "-":
    mutant = next(m for m in json.load(open(mutants))["mutants"] if m["name"] == name)
    for edit in mutant["edits"]:
        path = folder + "/" + edit["file"]
        text = open(path).read()
        assert text.count(edit["from"]) == 1, (name, edit["from"])
        open(path, "w").write(text.replace(edit["from"], edit["to"]))
EOF
  echo "// $1 $$ $(date +%s%N)" >>"$private/$1/stages.cpp"
}

# hidden COMMAND...: runs COMMAND with the project's parent folder closed to everyone but root.
# Without the image service, which would outlive the command in its mount namespace.
hidden() {
  mkdir -p "$private/keep"
  GRADER_IMAGE_SERVICE=off unshare --mount --propagation private bash -c '
    set -e
    hidden=$1 project=$2 keep=$3
    shift 3
    mount --rbind "$project" "$keep"
    mount -t tmpfs -o mode=0700 tmpfs "$hidden"
    mkdir -p "$project"
    mount --rbind "$keep" "$project"
    exec "$@"' hidden "$hidden" "$source_dir" "$private/keep" "$@"
}

# The report without what names where it was made.
comparable() {
  python3 -c '
import json, sys
report = json.load(open(sys.argv[1]))
report.pop("submission")
print(json.dumps(report, indent=1, sort_keys=True))' "$1"
}

# The hiding itself, or the test would test nothing: another user cannot read the project there.
hidden setpriv --reuid=65534 --regid=65534 --clear-groups test ! -e "$source_dir/README.md" ||
  fail "the namespace did not close $hidden"

mkdir -p "$private/tmp"
for mutant in - parent_on_wrong_side; do
  name=${mutant/-/reference}
  echo "== $name: graded as usual, then with every folder private"
  submission "$name-usual" "$mutant"
  submission "$name-private" "$mutant"
  status=0
  GRADER_IMAGE_SERVICE=off "$grade" --no-hidden "$private/$name-usual" --out "$private/$name-usual-report" >"$private/$name-usual.log" 2>&1 ||
    status=$?
  [ $status -le 1 ] || { cat "$private/$name-usual.log"; fail "$name: grading as usual failed (exit code $status)"; }
  status_private=0
  hidden env TMPDIR="$private/tmp" "$grade" --no-hidden "$private/$name-private" \
    --out "$private/$name-private-report" >"$private/$name-private.log" 2>&1 || status_private=$?
  cat "$private/$name-private.log"
  [ $status_private = $status ] || fail "$name: exit code $status_private, as usual $status"
  grep -q "does not compile" "$private/$name-private.log" && fail "$name: does not compile, in private folders"
  diff <(comparable "$private/$name-usual-report/report.json") \
    <(comparable "$private/$name-private-report/report.json") ||
    fail "$name: the reports differ (above: < as usual, > in private folders)"
  echo "   the same report.json"
done

echo "== bubblewrap turned off: one message at the start"
echo '{"sandbox": {"bubblewrap": false}}' >"$private/no-bubblewrap.json"
submission off -
status=0
hidden "$grade" --no-hidden --config "$private/no-bubblewrap.json" "$private/off" --out "$private/off-report" \
  >"$private/off.log" 2>&1 || status=$?
cat "$private/off.log"
[ $status = 3 ] || fail "exit code $status, not 3"
[ "$(grep -c . "$private/off.log")" = 1 ] || fail "not one line"
grep -q "cannot reach .*: $hidden (owner uid 0, mode 0700) is closed to other users" "$private/off.log" ||
  fail "the message does not name $hidden"
[ ! -e "$private/off-report/report.json" ] || fail "it graded all the same"

trap - EXIT
rm -rf "$private"
echo "grade_in_private_folders: passed"
