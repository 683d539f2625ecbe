#!/usr/bin/env bash
# Installs the Debian 12 packages lcmsph needs to build, test and plot, and only those missing.
# Does nothing (and never calls apt) when every package is already installed.
# Sourced by scripts/test.sh and scripts/run_example.sh; can also be run on its own.
set -euo pipefail

LCMSPH_PACKAGES=(
  cmake g++
  libtoml11-dev libcli11-dev libfmt-dev nlohmann-json3-dev libeigen3-dev
  libgtest-dev libbenchmark-dev
  libhypre-dev
  libgmsh-dev
  zlib1g-dev
  python3-matplotlib python3-numpy
  clang libclang-rt-14-dev
)

lcmsph_install_deps() {
  local missing=() package
  for package in "${LCMSPH_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q 'ok installed'; then
      missing+=("$package")
    fi
  done
  if [ "${#missing[@]}" -eq 0 ]; then
    return 0
  fi
  echo "installing missing Debian packages: ${missing[*]}" >&2
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    if ! command -v sudo >/dev/null 2>&1; then
      echo "error: packages missing (${missing[*]}) and not root, no sudo: install them and run again" >&2
      return 1
    fi
    sudo=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    -o Dpkg::Use-Pty=0 "${missing[@]}" >/dev/null
}

# Run directly (not sourced): install now.
if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  lcmsph_install_deps
fi
