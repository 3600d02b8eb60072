#!/usr/bin/env bash
# scripts/bench_identify.sh — identification from a recording: the time to identify from 2,000 and 20,000 samples
# (UR5, 6 DOF; Panda arm, 7 DOF; friction viscous, Coulomb, offset and motor inertia) natively
# (examples/bench_identify.rs, release) and in Node with the WebAssembly package (scripts/bench_identify.mjs),
# and the condition number of excite's trajectory against random Fourier trajectories of the same bounds.
# The recordings are made from Pinocchio by scripts/make_ident_fixtures.py into $OUT (default
# target/bench-identify). A benchmark, not a test.
#
#   scripts/bench_identify.sh [N]      N timed runs (default 3), median shown
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
N="${1:-3}"
[[ "$N" =~ ^[1-9][0-9]*$ ]] || { echo "bench_identify: N must be a positive integer, not '$N'" >&2; exit 2; }
OUT="${OUT:-$ROOT/target/bench-identify}"
PY=$(bash scripts/pyenv.sh | tail -n 1)
UR5=tests/data/reference/urdf/ur5.urdf
PANDA=tests/data/reference/urdf/panda_arm.urdf
SPECS=()
for robot in ur5 panda_arm; do
    urdf=$UR5; [ "$robot" = panda_arm ] && urdf=$PANDA
    for n in 2000 20000; do
        name="${robot}_${n}"
        [ -f "$OUT/${name}_train.csv" ] || "$PY" scripts/make_ident_fixtures.py --urdf "$urdf" --name "$name" \
            --samples "$n" --test-samples 0 --out "$OUT" >&2
        SPECS+=("$urdf:$OUT/${name}_train.csv")
    done
done

flock /tmp/symdyn-cargo.lock cargo build --release --example bench_identify >&2
echo "Native (release):"
target/release/examples/bench_identify "$N" "${SPECS[@]}" -- "$UR5" "$PANDA"
echo
echo "Node $(node --version), WebAssembly package pkg/:"
node scripts/bench_identify.mjs "$N" "${SPECS[@]}"
echo
echo "(load average $(cut -d' ' -f1-3 /proc/loadavg); 2 cores shared with other builds)"
