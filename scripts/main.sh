#!/usr/bin/env bash
# The main job: install what is missing, build, and render the reference animation headless at a
# few moments. Prints where the PNG files are.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default

out=build/default/renders
echo "Rendering the reference animation (headless, OSMesa) into $out:"
build/default/reference/skinning_reference --render 0,0.5,1,1.5,2.5,3.25,4.5,5.75 --size 512x512 --out "$out"
build/default/reference/skinning_reference --render-poses --skeleton --size 512x512 --out "$out/poses"
