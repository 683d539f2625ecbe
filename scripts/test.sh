#!/usr/bin/env bash
# Builds lcmsph (Release, in build/, warnings as errors) and runs every test: unit, command-line and
# validation; then builds the unit tests with AddressSanitizer and UndefinedBehaviorSanitizer (in
# build-sanitize/) and runs them, leaks checked.
# Usage: bash scripts/test.sh   (from anywhere; installs missing Debian packages first)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=scripts/install_deps.sh
source "$root/scripts/install_deps.sh"
lcmsph_install_deps

cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DLCMSPH_WERROR=ON  # warnings are errors
cmake --build "$root/build" -j 2
ctest --test-dir "$root/build" --output-on-failure

# Sanitizers: -O1 keeps the build short; any report fails (UBSan does not recover; LeakSanitizer
# needs full unwinding to match its suppressions of Open MPI's and hypre's exit-time leftovers).
cmake -S "$root" -B "$root/build-sanitize" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DLCMSPH_SANITIZE=ON -DLCMSPH_WERROR=ON -DLCMSPH_BUILD_BENCH=OFF
cmake --build "$root/build-sanitize" -j 2 --target lcmsph_unit_tests
echo "unit tests under AddressSanitizer and UndefinedBehaviorSanitizer:"
ASAN_OPTIONS=detect_leaks=1:fast_unwind_on_malloc=0:abort_on_error=1 \
LSAN_OPTIONS="suppressions=$root/tests/sanitize/lsan.supp:print_suppressions=0" \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  "$root/build-sanitize/tests/lcmsph_unit_tests" --gtest_brief=1
