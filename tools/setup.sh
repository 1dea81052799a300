#!/usr/bin/env bash
# Installs bioloco's Debian 12 build and run dependencies. Idempotent: packages that are already
# installed are skipped, so a second run costs a dpkg query only. Run as root (or with sudo).
# Usage: tools/setup.sh [--fast-simbody]   (--fast-simbody: also build the optimized Simbody of
#   tools/build_fast_simbody.sh, for tools/build.sh --fast-simbody)
set -euo pipefail
fast=0
for a in "$@"; do
  case "$a" in
    --fast-simbody) fast=1 ;;
    *) echo "tools/setup.sh: unknown option '$a' (known: --fast-simbody)" >&2; exit 2 ;;
  esac
done
here="$(cd "$(dirname "$0")" && pwd)"

packages=(
  build-essential cmake ninja-build ccache pkg-config
  libsimbody-dev libeigen3-dev libceres-dev libvtk9-dev libgtest-dev libyaml-cpp-dev
  libopenmpi-dev openmpi-bin xvfb xauth
  python3-dev pybind11-dev python3-numpy python3-pytest
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "[setup] all ${#packages[@]} Debian packages present"
else
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "[setup] installing: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
  echo "[setup] done"
fi
if [ "$fast" -eq 1 ]; then bash "$here/build_fast_simbody.sh"; fi
