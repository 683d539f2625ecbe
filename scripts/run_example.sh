#!/usr/bin/env bash
# Builds lcmsph (Release, in build/) and runs the paper's single-gate case (case 1, section 6.1) to the
# full fill (99 %, about 4.3 s simulated) with the Darcy-projection solver,
# examples/darcy/case1_single_gate.toml (some seconds on 2 cores), into runs/case1_single_gate, and
# draws its figures. The paper's weakly compressible solver on the same case is
# examples/paper/case1_single_gate.toml (about 30 minutes for the whole fill).
# Usage: bash scripts/run_example.sh   (from anywhere; installs missing Debian packages first)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=scripts/install_deps.sh
source "$root/scripts/install_deps.sh"
lcmsph_install_deps

cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" -j 2 --target lcmsph

cd "$root"
out="runs/case1_single_gate"
status=0
rm -rf "$out"  # a fresh run each time
build/lcmsph run examples/darcy/case1_single_gate.toml --out "$out" --plot || status=$?
echo
echo "results in $root/$out:"
echo "  figures/         snapshots, wetted fraction, gate pressure and fill-time map (PNG)"
echo "  timeseries.csv   filled fraction, front extent, gate pressure per output interval"
echo "  fill_time.csv    time at which each lattice node of the mold was first wetted"
echo "  summary.json     status, fill times, steps, time step, sound speed, max gate pressure"
echo "  case.toml        the case as run"
echo "  particles.pvd    open in ParaView (snapshots in particles/*.vtp)"
exit "$status"
