#!/usr/bin/env bash
# The bioloco binaries load the Simbody they were compiled for: Debian's library and the optimized build of
# tools/build_fast_simbody.sh share a soname, and mixing them (NDEBUG changes Simbody's State layout) corrupts memory.
# Usage: simbody_loaded.sh EXECUTABLE [FAST_SIMBODY_PREFIX]   (no prefix: Debian's library expected)
set -euo pipefail
exe=$1; prefix=${2:-}
libs=$(ldd "$exe")  # whole, then parsed: an early exit of the reader would SIGPIPE ldd under pipefail
lib=$(awk '$1 ~ /^libSimTKsimbody/ && !found {print $3; found = 1}' <<< "$libs")
[ -n "$lib" ] || { echo "FAIL: $exe does not load libSimTKsimbody"; ldd "$exe"; exit 1; }
lib=$(readlink -f "$lib")
if [ -n "$prefix" ]; then
  case "$lib" in "$(readlink -f "$prefix")"/*) ;; *) echo "FAIL: $exe loads $lib, not the optimized Simbody in $prefix"; exit 1 ;; esac
else
  case "$lib" in /usr/lib/*) ;; *) echo "FAIL: $exe loads $lib, not Debian's /usr/lib one"; exit 1 ;; esac
fi
echo "simbody_loaded: $exe loads $lib"
