#!/usr/bin/env bash
# scripts/bench_ident.sh — identification figures: base parameters (count, time to compute), operation counts
# of the regressor Y, the base regressor Y_b and P in standard and in base parameters, as one markdown table
# (examples/bench_ident.rs), next to SymPyBotics' published PUMA 560 figures.
#
#   scripts/bench_ident.sh [N] [URDF...]   N timed runs of identify per robot (default 5), median shown
#   BENCH_GROUPING=rules scripts/bench_ident.sh 1 tests/data/reference/urdf/tiago_dual.urdf   one grouping only
#
# Robots: puma560 (bundled), ur5, panda_arm, iiwa (tests/data/reference/urdf), or the URDFs given. A
# benchmark, not a test.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
N="${1:-5}"
[[ "$N" =~ ^[1-9][0-9]*$ ]] || { echo "bench_ident: N must be a positive integer, not '$N'" >&2; exit 2; }
shift || true
ROBOTS=("$@")
[[ ${#ROBOTS[@]} -gt 0 ]] || ROBOTS=(robots/puma560.urdf tests/data/reference/urdf/{ur5,panda_arm,iiwa}.urdf)

flock /tmp/symdyn-cargo.lock cargo build --release --example bench_ident >&2
target/release/examples/bench_ident "$N" "${ROBOTS[@]}"
echo
echo "SymPyBotics, PUMA 560 (standard DH): base regressor 693/483 with 36 base parameters, full regressor 996/685 with 60."
echo "(load average $(cut -d' ' -f1-3 /proc/loadavg); 2 cores shared with other builds)"
