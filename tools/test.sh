#!/usr/bin/env bash
# README command (2): install dependencies, build (Release), run the whole test suite with CTest.
# Usage: tools/test.sh [--fast-simbody]   (the same with the optimized Simbody: tools/build_fast_simbody.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh "$@"
bash tools/build.sh "$@"
# Rendering tests need an X server even for offscreen VTK: use a virtual one when there is no display.
runner=()
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null 2>&1; then
  runner=(xvfb-run -a -s "-screen 0 1280x1024x24")
fi
"${runner[@]}" ctest --test-dir build --output-on-failure --timeout 600 -j "$(nproc)"
