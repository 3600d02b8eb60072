#!/usr/bin/env bash
# Floating bases (free-flyer root): URDF -> C time and operation counts, floating against fixed, for Solo-12
# and the G1 (29 joints); and, in the same run, the floating C's inverse dynamics and inertia matrix against
# Pinocchio's rnea and crba on a JointModelFreeFlyer model (pin 4.1.0 wheel), the same random states, with
# their agreement.
#
#   scripts/bench_floating.sh
#
# Environment: BENCH_ITERS (calls per timing run, default 200000), BENCH_RUNS (median of, default 5),
# SYMDYN_BENCH_NO_BUILD=1 (don't `cargo build --release`). Work files: target/bench-floating/.
# Pinocchio is linked without -march=native (its prebuilt URDF parser and Eigen's alignment disagree).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
ITERS="${BENCH_ITERS:-200000}"
RUNS="${BENCH_RUNS:-5}"
OUT="$ROOT/target/bench-floating"
mkdir -p "$OUT"
log() { echo "bench_floating: $*" >&2; }

SYMDYN="$ROOT/target/release/symdyn"
if [ "${SYMDYN_BENCH_NO_BUILD:-0}" != "1" ]; then
    flock /tmp/symdyn-cargo.lock cargo build --release --quiet --bin symdyn \
        || { [ -x "$SYMDYN" ] && log "warning: cargo build failed, using the existing $SYMDYN"; }
fi
[ -x "$SYMDYN" ] || { log "$SYMDYN missing"; exit 1; }

# Pinocchio's headers, definitions and libraries from the wheel (as scripts/bench_rnea.sh finds them)
# shellcheck source=scripts/pin_flags.sh
source scripts/pin_flags.sh

ROBOTS=("solo12 tests/data/reference/urdf/solo12.urdf" "g1 tests/data/reference/urdf/g1.urdf")
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }
counts() { # "mul/add" of a function in a C file's header
    sed -nE "s/^ \*   $2: ([0-9]+)\/([0-9]+)\/[0-9]+ .*/\1\/\2/p" "$1" | head -n 1
}
EXPORT_ROWS=()
TIME_ROWS=()
for entry in "${ROBOTS[@]}"; do
    name=${entry%% *}
    urdf=${entry#* }
    for base in fixed floating; do
        dir="$OUT/$name-$base"
        mkdir -p "$dir"
        flag=()
        [ "$base" = floating ] && flag=(--floating-base)
        # URDF -> C of every output: best of 3
        best=""
        for _ in 1 2 3; do
            t0=$(date +%s.%N)
            "$SYMDYN" export "$urdf" "${flag[@]}" --lang c -o "$dir/$name.c" 2>/dev/null
            t1=$(date +%s.%N)
            s=$(secs "$t0" "$t1")
            if [ -z "$best" ] || awk -v a="$s" -v b="$best" 'BEGIN { exit !(a < b) }'; then best=$s; fi
        done
        EXPORT_ROWS+=("$name $base $(sed -nE 's/^#define [A-Z0-9_]+_DOF ([0-9]+)$/\1/p' "$dir/$name.h") $best $(counts "$dir/$name.c" inverse_dynamics) $(counts "$dir/$name.c" inertia_matrix)")
    done
    dir="$OUT/$name-floating"
    prefix=$(sed -nE 's/^void ([A-Za-z0-9_]+)_inverse_dynamics\(.*/\1/p' "$dir/$name.h" | head -n 1)
    gcc -O2 -c "$dir/$name.c" -o "$dir/symdyn.o"
    log "$name: compiling the driver against Pinocchio (g++ -O3, ~30 s)"
    g++ "${CXXFLAGS[@]}" -DSYMDYN_HEADER="\"$dir/$name.h\"" -DSYMDYN_ID="${prefix}_inverse_dynamics" \
        -DSYMDYN_H="${prefix}_inertia_matrix" bench/floating_main.cpp "$dir/symdyn.o" "${LIBS[@]}" -lm -o "$dir/floating_bench"
    log "$name: timing ($RUNS runs x $ITERS calls)"
    TIME_ROWS+=("$name $("$dir/floating_bench" "$ROOT/$urdf" "$ITERS" "$RUNS" | sed -n 's/^RESULT //p')")
done

echo
echo "URDF -> C (every output, best of 3 runs of symdyn export --lang c; $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg))"
printf '%s\n' "${EXPORT_ROWS[@]}" | awk '
BEGIN { printf "%-8s %-9s %4s %10s %18s %18s\n", "robot", "base", "DOF", "export s", "P mul/add", "H mul/add" }
{ printf "%-8s %-9s %4s %10s %18s %18s\n", $1, $2, $3, $4, $5, $6 }'
echo
echo "Floating base, ns per call (median of $RUNS runs of $ITERS calls); symdyn C gcc -O2, Pinocchio pin $("$PY" -c 'import pinocchio; print(pinocchio.__version__)') free-flyer, g++ -O3"
printf '%s\n' "${TIME_ROWS[@]}" | awk '
BEGIN { printf "%-8s %4s %12s %12s %9s %12s %12s %9s %12s %12s\n", "robot", "nv", "symdyn P", "pin rnea", "speed-up", "symdyn H", "pin crba", "speed-up", "tau rel diff", "H rel diff" }
{ printf "%-8s %4s %12s %12s %8.2fx %12s %12s %8.2fx %12s %12s\n", $1, $2, $3, $4, $4 / $3, $5, $6, $6 / $5, $7, $8 }'
