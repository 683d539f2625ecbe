#!/usr/bin/env bash
# Builds lcmsph (Release, in build/) and runs every test: unit, command-line and validation.
# Usage: bash scripts/test.sh   (from anywhere; installs missing Debian packages first)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=scripts/install_deps.sh
source "$root/scripts/install_deps.sh"
lcmsph_install_deps

cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DLCMSPH_WERROR=ON  # warnings are errors
cmake --build "$root/build" -j 2
ctest --test-dir "$root/build" --output-on-failure
