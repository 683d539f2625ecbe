#!/usr/bin/env bash
# Builds lcmsph (Release, in build/, warnings as errors) and runs every test: unit, command-line and
# validation; then builds the unit tests with AddressSanitizer and UndefinedBehaviorSanitizer (in
# build-sanitize/) and runs them, leaks checked; then fuzzes the case-file reader for 60 s (clang's
# libFuzzer, in build-fuzz/), and the reading of the CAD helper's answer for 30 s.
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
# (malformed ones included) and of past findings, for 60 s; then the reading of the CAD helper's answer
# (a 3D part's surface) for 30 s. A crash, hang (10 s), leak or sanitizer report fails and leaves the
# input in build-fuzz/ (copy it to tests/fuzz/regressions/, or tests/fuzz/surface_seeds/).
cmake -S "$root/tests/fuzz" -B "$root/build-fuzz" -DCMAKE_CXX_COMPILER=clang++
cmake --build "$root/build-fuzz" -j 2
seeds="$(mktemp -d)"
surface_seeds="$(mktemp -d)"
trap 'rm -rf "$seeds" "$surface_seeds"' EXIT
for seed in "$root"/examples/*/*.toml "$root"/tests/data/*.toml "$root"/tests/data/bad/*.toml "$root"/tests/fuzz/regressions/*; do
  relative="${seed#"$root"/}"
  cp "$seed" "$seeds/${relative//\//_}"  # examples/paper/x.toml -> examples_paper_x.toml: no clashes
done
cp "$root"/tests/fuzz/surface_seeds/* "$surface_seeds/"

# fuzz TARGET SECONDS SEED_DIR WHAT KEEP_IN: runs build-fuzz/TARGET, its log in build-fuzz/TARGET.log.
fuzz() {
  local target="$1" seconds="$2" corpus="$3" what="$4" keep_in="$5" log="$root/build-fuzz/$1.log"
  echo "fuzzing $what for $seconds s ($(ls "$corpus" | wc -l) seeds):"
  if ! "$root/build-fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
      -print_final_stats=1 -artifact_prefix="$root/build-fuzz/" "$corpus" > "$log" 2>&1; then
    tail -n 60 "$log"
    echo "error: the fuzzer found an input that fails (see build-fuzz/); add it to $keep_in" >&2
    exit 1
  fi
  grep -E "^stat::number_of_executed_units|^Done" "$log"
}
fuzz lcmsph_fuzz_case_file 60 "$seeds" "the case-file reader" tests/fuzz/regressions/
fuzz lcmsph_fuzz_surface_document 30 "$surface_seeds" "the reading of the CAD helper's answer" tests/fuzz/surface_seeds/
