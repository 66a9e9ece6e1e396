#!/usr/bin/env bash
# Checks that a student kit (scripts/make-kit.sh) holds nothing of the solution, by name and by
# content, so that a kit can be handed out without the reference leaking with it.
#   tests/kit/check_kit_contents.sh KIT_DIR SOURCE_DIR
# SOURCE_DIR is the project the kit was made from: its reference/ is what must not be in the kit.
# Prints one line per violation, with the file (and the line where there is one); exits 1 when
# there is any, 2 on wrong usage, 0 when the kit is clean. make-kit.sh runs it before it packs, and
# tests/kit/test_kit.sh runs it on the kit and on copies contaminated on purpose (it must fail there).
set -euo pipefail
if [ $# -ne 2 ] || [ ! -d "$1" ] || [ ! -f "$2/reference/stages.cpp" ]; then
  echo "usage: tests/kit/check_kit_contents.sh KIT_DIR SOURCE_DIR (SOURCE_DIR with reference/stages.cpp)" >&2
  exit 2
fi
kit=$(cd "$1" && pwd)
source_dir=$(cd "$2" && pwd)
violations=0
violation() {
  echo "check_kit_contents: $1"
  violations=$((violations + 1))
}
cd "$kit"

# By name. reference-renders/ is the one exception: the reference's pictures, which students are
# meant to see (PNG files only, checked below). *hidden* is the instructor's data for the hidden
# checks (grader/config/hidden.json: their inputs and seed); the grader's code that reads it
# (grader/grading/hidden_checks.cpp) is part of the kit's grader.
while IFS= read -r -d '' path; do
  violation "${path#./}: named like the solution or the hidden checks (reference*, mutants*, written_apart, *hidden*)"
done < <(find . -mindepth 1 \( -path ./reference-renders -prune \) -o \( -iname 'reference*' -o \
  -iname 'mutants*' -o -iname 'written_apart' -o \( -iname '*hidden*' ! -name '*.cpp' ! -name '*.hpp' \) \) -print0)
while IFS= read -r -d '' path; do
  violation "${path#./}: reference-renders/ must hold PNG files only"
done < <(find ./reference-renders -type f ! -iname '*.png' -print0 2>/dev/null)
# The mistake models' code (checks/mistake_models.hpp) computes the stages' answers: the kit's grader
# reads their answers from the golden data instead.
[ ! -e grader/instructor_only ] || violation "grader/instructor_only/: the mistake models' code, not part of a student kit"
# Nor may a kit file define a function that the mistake models' code defines, whatever its folder:
# each of them computes some stage's answer, right or wrong (a function named like it, defined
# elsewhere, is the same code moved out of the folder the kit leaves out).
defined_names() { # the names of the functions defined at the start of a line in FILES
  grep -hoE '^[A-Za-z_][A-Za-z0-9_:<>, ]*[ *&]([A-Za-z_][A-Za-z0-9_]*)\(' "$@" |
    sed -E 's/.*[ *&]([A-Za-z_][A-Za-z0-9_]*)\($/\1/' | sort -u
}
mapfile -t instructor_files < <(find "$source_dir/grader/instructor_only" -name '*.cpp' 2>/dev/null)
if [ "${#instructor_files[@]}" -gt 0 ]; then
  while IFS= read -r name; do
    while IFS= read -r hit; do
      violation "${hit#./}: defines $name(), which grader/instructor_only/ defines: it computes a stage's answer"
    done < <(grep -rnE --include='*.cpp' --include='*.hpp' --include='*.h' --include='*.cc' \
      "^[A-Za-z_][A-Za-z0-9_:<>, ]*[ *&]$name\(" . | cut -d: -f1,2 || true)
  done < <(comm -23 <(defined_names "${instructor_files[@]}") <(grep -ohE '[A-Za-z_][A-Za-z0-9_]*\(' \
    "$source_dir/grader/checks/mistake_models.hpp" | tr -d '(' | sort -u)) # but the interface it declares
fi
# Nor may the kit's grader blend as stage 4 does: the blends its checks name come from the golden
# data, and where it finds a student's weight it measures where the result lies, without blending.
while IFS= read -r hit; do
  violation "${hit#./}: calls glm::slerp or glm::mix, stage 4's blend: the kit's grader takes blends from the golden data"
done < <(grep -rnE --include='*.cpp' --include='*.hpp' --include='*.h' 'glm::(slerp|mix)(<[^>]*>)?\(' grader | cut -d: -f1,2 || true)
# The tests embed the reference (mutants are made from it), bench/ and tools/ link it, the slides'
# sources build figures from mutants: none of them belong in a kit, whatever their files are named.
for folder in tests bench tools .git; do
  [ ! -e "$folder" ] || violation "$folder/: not part of a student kit"
done
while IFS= read -r -d '' path; do
  violation "${path#./}: slides/ may hold the built PDFs only, not their sources"
done < <(find ./slides -mindepth 1 ! -type d ! -name '*.pdf' -print0 2>/dev/null)

# Compiled code: the reference's library or objects decompile to the solution, and a kit is built by
# the student, so it needs no binary code of any kind. By magic number (ELF, ar archive, LLVM
# bitcode) and by name, so that a renamed file does not slip through.
while IFS= read -r -d '' path; do
  magic=$(head -c 8 "$path" | od -An -tx1 | tr -d ' \n')
  case "$magic" in
  7f454c46*) violation "${path#./}: an ELF file (program, object or shared library)" ;;
  213c617263683e0a*) violation "${path#./}: an ar archive (static library)" ;;
  4243c0de*) violation "${path#./}: LLVM bitcode" ;;
  esac
  case "$path" in
  *.o | *.obj | *.a | *.so | *.so.* | *.lib | *.dll | *.dylib | *.gch | *.pch)
    violation "${path#./}: named like compiled code" ;;
  esac
done < <(find . -type f -print0)

# The names of the reference's build targets (reference/CMakeLists.txt, grader/CMakeLists.txt):
# found in a kit, they come from the reference's build (a CMake cache, compile_commands.json, an
# object's symbols). The project's own build files may name them in the branch that runs only where
# reference/ is, so a CMake file that is the project's, unchanged, does not count.
while IFS= read -r hit; do
  file=${hit%%:*}
  case "$file" in
  */CMakeLists.txt | *.cmake) ! cmp -s "$file" "$source_dir/${file#./}" || continue ;;
  esac
  violation "${hit#./}: names the reference's build (reference_stages)"
done < <(grep -rna -o 'reference_stages[A-Za-z0-9_]*' . || true)

# By content: no run of 3 consecutive non-trivial lines of the reference's three files in any text
# file of the kit. Lines are compared without any whitespace (reformatting does not hide a copy);
# blank lines, lines of punctuation only, comment-only lines and #include lines are skipped, on both
# sides, and so are trailing // comments. The skeleton shares some runs with the reference on
# purpose (the shader's uniforms and rotate(), the functions' signatures): runs that the project's
# own student/stages.cpp or shaders/skinning*.vert also hold are handed out anyway and do not count.
# They are taken from SOURCE_DIR, not from the kit, so that a kit cannot excuse its own copy; a
# solution committed into the skeleton itself is the kit test's to catch (it grades the skeleton).
normalise='
function norm(s) {
  sub(/\r$/, "", s)
  sub(/^[ \t]*\/\/.*/, "", s)
  sub(/[ \t]\/\/.*$/, "", s)
  gsub(/[ \t]+/, "", s)
  if (s !~ /[A-Za-z0-9]/ || s ~ /^(\/\*|\*|#include)/) return ""
  return s
}'
runs() { # the runs of 3 non-trivial lines of each file, one per line, as "L1<US>L2<US>L3<TAB>line"
  awk "$normalise"'
    FNR == 1 { n = 0 }
    { line = norm($0); if (line == "") next
      n++; text[n] = line; at[n] = FNR
      if (n >= 3) print text[n - 2] "\037" text[n - 1] "\037" text[n] "\t" at[n - 2] }' "$@"
}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# The mistake models' code (grader/instructor_only/) is looked for as the reference is; the rest of the
# grader, which the kit holds, shares some lines with it (namespaces, a reply's reading): those are
# given too.
mapfile -t shipped < <(find "$source_dir/grader" \( -path "$source_dir/grader/instructor_only" -prune \) -o \
  -type f \( -name '*.cpp' -o -name '*.hpp' \) -print)
runs "$source_dir/student/stages.cpp" "$source_dir/shaders/skinning.vert" "$source_dir/shaders/skinning_dq.vert" \
  "${shipped[@]}" | cut -f1 |
  sort -u >"$scratch/given"
runs "$source_dir/reference/stages.cpp" "$source_dir/reference/skinning.vert" "$source_dir/reference/skinning_dq.vert" \
  "${instructor_files[@]}" |
  cut -f1 | sort -u | comm -23 - "$scratch/given" >"$scratch/secret"
while IFS= read -r -d '' path; do
  grep -Iq . "$path" || continue # binary (PNG, the model's .bin files) or empty
  while IFS=$'\t' read -r line; do
    violation "${path#./}:$line: 3 lines of reference/stages.cpp, skinning.vert, skinning_dq.vert or grader/instructor_only/"
  done < <(runs "$path" | awk -F'\t' 'FILENAME != "-" { secret[$0]; next } $1 in secret { print $2 }' "$scratch/secret" -)
done < <(find . -type f -print0)

if [ "$violations" -gt 0 ]; then
  echo "check_kit_contents: $kit: $violations violations: this kit must not be handed out"
  exit 1
fi
echo "check_kit_contents: $kit: nothing of the solution found ($(wc -l <"$scratch/secret") runs of the reference looked for)"
