#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs; does nothing when they are all present.
# Runs as root, or through sudo on a student's own machine.
#   scripts/install-deps.sh            what building, running and grading need, and the developers' tools
#   scripts/install-deps.sh --student  what building, running and grading need only
#   scripts/install-deps.sh --slides   and TeX for the slides (about 115 MB to download, 335 MB installed)
#   scripts/install-deps.sh --window-only  what the preset window-only needs: the window program alone
# The student kit (scripts/make-kit.sh) has no tests/ folder: there --student is the default, so the
# kit's copy of this file installs no developers' tools without a package list of its own.
set -euo pipefail

# The window program alone (the preset window-only, SKINNING_WINDOW_ONLY).
window_packages=(
  build-essential cmake ninja-build
  libglm-dev            # maths: vectors, matrices, quaternions
  libglfw3-dev          # the window
  libgl-dev             # OpenGL headers
)
packages=(
  "${window_packages[@]}" pkg-config
  libosmesa6-dev mesa-common-dev  # headless rendering (llvmpipe)
  libopenimageio-dev openimageio-tools  # PNG files and image comparison; oiiotool/idiff for looking
  nlohmann-json3-dev    # the grader's config and reports
  libxxhash-dev         # the grader's cache names: a fast hash of the runner and the model
  libarchive-dev        # grading a class: the students' .zip and .tar.gz, unpacked with checks of our own
  xvfb xauth            # a virtual X server: the window without a display, and the window test
  bubblewrap            # the grader confines student code with it
)
# The instructor's tools the kit leaves out: the importer of rigged characters (tools/model_import), and
# the similarity check of a class.
instructor_packages=(
  libtinygltf-dev       # glTF 2.0 (.gltf, .glb)
  libassimp-dev         # FBX and Collada, Mixamo's formats
  assimp-utils          # the assimp program: a second reader of what export-gltf writes, and FBX for the tests
  similarity-tester     # grade --class --similarity: sim_c++ and sim_c compare the submissions
)
# The developers' tools: the tests, the benchmarks and the fuzzers, none of which is in the kit.
developer_packages=(
  libgtest-dev libgmock-dev libbenchmark-dev
  libxml2-utils         # xmllint: the tests check the JUnit report is well-formed XML
  chromium              # headless: the tests open the HTML reports and take screenshots
  zip unzip             # scripts/make-kit.sh packs Gradescope's autograder; the tests unpack it
  python3-yaml          # the tests read the CI templates (ci/) as the platforms parse them
  clang-14 libclang-rt-14-dev  # the fuzz preset: clang++-14 and its libFuzzer and sanitizer runtimes
  libc++-14-dev libc++abi-14-dev  # the window program compiled with LLVM's standard library, as on macOS
  ccache                # scripts/test.sh: the kit's build takes the default build's compiles
)
student_only=false
[ -d "$(dirname "$0")/../tests" ] || student_only=true
window_only=false

for arg in "$@"; do
  case "$arg" in
    --student) student_only=true ;;
    --window-only) window_only=true ;;
    --slides) packages+=(
        texlive-luatex texlive-latex-recommended texlive-pictures  # LuaLaTeX, beamer and fontspec, TikZ and pgfplots
        texlive-lang-cyrillic fonts-dejavu-core  # Russian hyphenation; a font with Cyrillic
        latexmk
        poppler-utils         # pdfinfo, pdfimages: the slides' tests; pdftoppm to look at the pages
      ) ;;
    *) echo "usage: scripts/install-deps.sh [--student] [--slides] [--window-only]" >&2; exit 2 ;;
  esac
done
if "$window_only"; then
  packages=("${window_packages[@]}")
elif ! "$student_only"; then
  packages+=("${instructor_packages[@]}" "${developer_packages[@]}")
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
