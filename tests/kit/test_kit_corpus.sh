#!/usr/bin/env bash
# The student kit's grader on the project's corpus: every mutant, correct variant and written-apart
# submission, and the skeleton (tests/submissions/), graded as classes by their configs, must get the
# reports this build's grader gave them (--no-hidden): the kit's grader has no code of the mistake
# models, only their answers in the golden data, and must name every mistake alike.
#   tests/kit/test_kit_corpus.sh SOURCE_DIR BUILD_DIR
# Needs what two ctest fixtures leave in BUILD_DIR: student-kit/, the kit the test student_kit
# unpacked and built, and corpus-reports/<case>/report.json, the reports of test_grader_mutants's
# gradings of each case (keep_for_the_kit there); it builds nothing and grades each case once.
# Its folder, BUILD_DIR/student-kit-corpus, is removed when it passed and kept when it did not.
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: tests/kit/test_kit_corpus.sh SOURCE_DIR BUILD_DIR" >&2
  exit 2
fi
source_dir=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
student_kit=$build/student-kit/autograder/source/skinning-kit
reports=$build/corpus-reports
fail() {
  echo "test_kit_corpus: $*"
  exit 1
}
[ -x "$student_kit/build/default/grader/grade" ] || fail "no kit built in $student_kit: the test student_kit builds it"
[ -d "$reports" ] || fail "no $reports: the gradings of test_grader_mutants keep them"
started=$SECONDS
corpus=$build/student-kit-corpus
rm -rf "$corpus"
mkdir -m 700 "$corpus"
trap 'echo "test_kit_corpus: failed; left for a look: $corpus"' EXIT

SKINNING_CORPUS_OUT=$corpus "$build/tests/test_grader_mutants" --gtest_filter=Corpus.IsWrittenAsClassesByConfig \
  >"$corpus/corpus.log" 2>&1 || { cat "$corpus/corpus.log"; fail "the corpus could not be written"; }
graded_classes=0
for class in "$corpus"/class-*/; do
  class=${class%/}
  options=(--no-html --no-colour --jobs 2)
  [ ! -f "$class.json" ] || options+=(--config "$class.json")
  status=0
  (cd "$student_kit" && build/default/grader/grade --class "$class" --out "$class-kit" "${options[@]}") \
    >"$class-kit.log" 2>&1 || status=$?
  [ "$status" -le 1 ] || { cat "$class-kit.log"; fail "the kit's grader could not grade $class"; }
  python3 "$source_dir/tests/kit/compare_class_reports.py" "$class" "$reports" "$class-kit" ||
    fail "the kit graded $class otherwise than the instructor's grader (above)"
  graded_classes=$((graded_classes + 1))
done
[ "$graded_classes" -gt 0 ] || fail "no class in $corpus"
trap - EXIT
rm -rf "$corpus"
echo "test_kit_corpus: passed in $((SECONDS - started)) s"
