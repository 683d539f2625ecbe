#!/usr/bin/env bash
# Builds lcmsph (Release, in build/, warnings as errors) and runs every test: unit, command-line and
# validation; then builds the unit tests with AddressSanitizer and UndefinedBehaviorSanitizer (in
# build-sanitize/) and runs them, leaks checked; then fuzzes the case-file reader for 60 s (clang's
# libFuzzer, in build-fuzz/).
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

# Fuzzing: the case-file reader and geometry checks on mutations of every shipped and test case file
# (malformed ones included) and of past findings, for 60 s; a crash, hang (10 s), leak or sanitizer
# report fails and leaves the input in build-fuzz/ (copy it to tests/fuzz/regressions/).
cmake -S "$root/tests/fuzz" -B "$root/build-fuzz" -DCMAKE_CXX_COMPILER=clang++
cmake --build "$root/build-fuzz" -j 2
seeds="$(mktemp -d)"
trap 'rm -rf "$seeds"' EXIT
for seed in "$root"/examples/*/*.toml "$root"/tests/data/*.toml "$root"/tests/data/bad/*.toml "$root"/tests/fuzz/regressions/*; do
  relative="${seed#"$root"/}"
  cp "$seed" "$seeds/${relative//\//_}"  # examples/paper/x.toml -> examples_paper_x.toml: no clashes
done
echo "fuzzing the case-file reader for 60 s ($(ls "$seeds" | wc -l) seeds):"
if ! "$root/build-fuzz/lcmsph_fuzz_case_file" -max_total_time=60 -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
    -print_final_stats=1 -artifact_prefix="$root/build-fuzz/" "$seeds" > "$root/build-fuzz/fuzz.log" 2>&1; then
  tail -n 60 "$root/build-fuzz/fuzz.log"
  echo "error: the fuzzer found an input that fails (see build-fuzz/); add it to tests/fuzz/regressions/" >&2
  exit 1
fi
grep -E "^stat::number_of_executed_units|^Done" "$root/build-fuzz/fuzz.log"
