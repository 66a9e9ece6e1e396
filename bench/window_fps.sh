#!/usr/bin/env bash
# The window's frame rate under Xvfb (no GPU: Mesa llvmpipe through GLX), median of 5 runs of
# 300 frames each. Usage: bench/window_fps.sh [build dir, default build/default]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/default}
for program in reference/skinning_reference student/skinning_student; do
  rates=()
  for run in 1 2 3 4 5; do
    line=$(xvfb-run -a -s '-screen 0 1280x1024x24' "$build/$program" --frames 300 | grep 'rendered')
    rates+=("$(echo "$line" | awk '{print $(NF-1)}')")
  done
  median=$(printf '%s\n' "${rates[@]}" | sort -n | sed -n 3p)
  echo "$program: window 1024x768, fps per run: ${rates[*]}; median $median"
done
