#!/usr/bin/env bash
# README command (2): install dependencies, build (Release), run the whole test suite with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh
ctest --test-dir build --output-on-failure --timeout 600 -j "$(nproc)"
