#!/usr/bin/env bash
# Configures and builds bioloco (Release, Ninja, ccache when present) into ./build (or $BIOLOCO_BUILD_DIR).
# Usage: tools/build.sh [--fast-simbody] [extra cmake -D options]
#   --fast-simbody: link the optimized Simbody of tools/build_fast_simbody.sh (its prefix: $BIOLOCO_FAST_SIMBODY_PREFIX,
#   else /opt/bioloco/simbody-3.7-fast) instead of Debian's; without it, Debian's libsimbody-dev. The choice is made
#   at every call, so the same build folder can switch (a switch rebuilds everything).
set -euo pipefail
cd "$(dirname "$0")/.."
simbody=(-DBIOLOCO_FAST_SIMBODY_PREFIX=)
args=()
for a in "$@"; do
  if [ "$a" = "--fast-simbody" ]; then
    simbody=(-DBIOLOCO_FAST_SIMBODY_PREFIX="${BIOLOCO_FAST_SIMBODY_PREFIX:-/opt/bioloco/simbody-3.7-fast}")
  else
    args+=("$a")
  fi
done
launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
dir=${BIOLOCO_BUILD_DIR:-build}
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "${simbody[@]}" "${args[@]}"
cmake --build "$dir" --parallel "$(nproc)"
