#!/usr/bin/env bash
# Builds an optimized Simbody 3.7 (-O3, NDEBUG: Simbody's debug checks off) from Debian's own source package, the
# same version as the installed libsimbody-dev, and installs it into a prefix of its own. bioloco then links it
# instead of the Debian library when configured with the prefix (tools/build.sh --fast-simbody; docs/benchmarks.md
# measures the difference). The Debian package stays installed and stays the default.
#
# Usage (as root, after tools/setup.sh): tools/build_fast_simbody.sh [PREFIX]
#   PREFIX defaults to $BIOLOCO_FAST_SIMBODY_PREFIX, else /opt/bioloco/simbody-3.7-fast.
# Idempotent: a prefix that already holds this build is left as it is (a second run costs a file test).
# Needs: network access to Debian's source archive (a deb-src entry is added for the configured mirrors),
# ~400 MB of disk while building, about 7 minutes on 2 idle cores.
set -euo pipefail
prefix=${1:-${BIOLOCO_FAST_SIMBODY_PREFIX:-/opt/bioloco/simbody-3.7-fast}}
marker="$prefix/share/bioloco-fast-simbody.txt"
if [ -f "$marker" ]; then
  echo "[fast-simbody] present: $prefix ($(head -n 1 "$marker"))"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

version=$(dpkg-query -W -f='${Version}' libsimbody-dev 2>/dev/null || true)
[ -n "$version" ] || { echo "[fast-simbody] libsimbody-dev is not installed: run tools/setup.sh first" >&2; exit 2; }

# Source entries for the binary mirrors already configured (deb822 format, Debian 12's default).
src_list=/etc/apt/sources.list.d/bioloco-deb-src.sources
if ! grep -rqs "deb-src" /etc/apt/sources.list /etc/apt/sources.list.d/; then
  echo "[fast-simbody] adding deb-src entries ($src_list)"
  sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources | $SUDO tee "$src_list" > /dev/null
  $SUDO apt-get update -qq
fi
if ! command -v dpkg-source > /dev/null; then
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends dpkg-dev
fi

work=$(mktemp -d /tmp/bioloco-fast-simbody.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
echo "[fast-simbody] fetching the source of simbody $version"
apt-get source -qq "simbody=$version" > /dev/null
srcdir=$(find . -maxdepth 1 -type d -name 'simbody-*' | head -n 1)
[ -n "$srcdir" ] || { echo "[fast-simbody] apt-get source gave no simbody-* folder" >&2; exit 1; }

launcher=()
if command -v ccache > /dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
# Release = -O3 -DNDEBUG. No -march=native: the libraries must run on any x86-64 machine the prefix is copied to.
# Libraries only: no examples, tests or visualizer (Simbody 3.7 still needs the visualizer install folder named).
cmake -S "$srcdir" -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
  -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_INSTALL_LIBDIR=lib \
  -DBUILD_EXAMPLES=OFF -DBUILD_TESTING=OFF -DBUILD_VISUALIZER=OFF -DBUILD_STATIC_LIBRARIES=OFF \
  -DSIMBODY_VISUALIZER_INSTALL_DIR=libexec/simbody -DINSTALL_DOCS=OFF > "$work/configure.log" 2>&1 || { cat "$work/configure.log" >&2; exit 1; }
echo "[fast-simbody] building (libraries only, $(nproc) jobs)"
start=$(date +%s)
cmake --build build --parallel "$(nproc)" > "$work/build.log" 2>&1 || { tail -n 40 "$work/build.log" >&2; exit 1; }
$SUDO cmake --install build > /dev/null
$SUDO mkdir -p "$prefix/share"
printf 'simbody %s, CMAKE_BUILD_TYPE=Release (-O3 -DNDEBUG), built %s in %d s\n' "$version" "$(date -u +%FT%TZ)" \
  $(( $(date +%s) - start )) | $SUDO tee "$marker" > /dev/null
echo "[fast-simbody] installed into $prefix ($(cat "$marker"))"
