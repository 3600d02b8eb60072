#!/usr/bin/env bash
# Time per call of symdyn's generated C derivatives of the inverse dynamics (dP: dtau/dq and dtau/ddq) and
# forward dynamics (FD) against Pinocchio's computeRNEADerivatives and aba (pin 4.1.0 wheel, C++), and CasADi's
# C of urdf2casadi's RNEA and of its Jacobian with respect to (q, dq) (serial chains only), same random states,
# one run; every result checked against Pinocchio's.
#
#   scripts/bench_motion.sh             robots: ur5, panda_arm, iiwa (tests/data/reference/urdf), g1 (29 DOF)
#
# Environment: BENCH_ITERS (calls per timing run, default 200000; g1 gets a quarter), BENCH_RUNS (runs, median
# taken, default 7), SYMDYN_BENCH_NO_BUILD=1 (don't `cargo build --release`),
# SYMDYN_BIN (another symdyn binary, not built). Installs casadi and urdf2casadi
# into the project venv (scripts/pyenv.sh) when missing. Work files: target/bench-motion/.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
ITERS="${BENCH_ITERS:-200000}"
RUNS="${BENCH_RUNS:-7}"
OUT="$ROOT/target/bench-motion"
mkdir -p "$OUT"
log() { echo "bench_motion: $*" >&2; }

SYMDYN="${SYMDYN_BIN:-$ROOT/target/release/symdyn}"
if [ "${SYMDYN_BENCH_NO_BUILD:-0}" != "1" ] && [ -z "${SYMDYN_BIN:-}" ]; then
    flock /tmp/symdyn-cargo.lock cargo build --release --quiet --bin symdyn \
        || { [ -x "$SYMDYN" ] && log "warning: cargo build failed, using the existing $SYMDYN"; }
fi
[ -x "$SYMDYN" ] || { log "$SYMDYN missing"; exit 1; }

# shellcheck source=scripts/pin_flags.sh
PIN_EXTRA_PACKAGES="casadi urdf2casadi" source scripts/pin_flags.sh

PIN_O="$OUT/pin_motion.o"
FLAGS_STAMP="$OUT/pin_motion.flags"
if [ ! -f "$PIN_O" ] || [ bench/pin_motion.cpp -nt "$PIN_O" ] || [ "$(cat "$FLAGS_STAMP" 2>/dev/null)" != "${CXXFLAGS[*]}" ]; then
    log "compiling bench/pin_motion.cpp (g++ -O3, Pinocchio headers; ~30 s)"
    g++ "${CXXFLAGS[@]}" -c bench/pin_motion.cpp -o "$PIN_O"
    echo "${CXXFLAGS[*]}" > "$FLAGS_STAMP"
fi

G1_URDF="$PREFIX/share/example-robot-data/robots/g1_description/urdf/g1_29dof_rev_1_0.urdf"
ROBOTS=(
    "ur5 tests/data/reference/urdf/ur5.urdf"
    "panda_arm tests/data/reference/urdf/panda_arm.urdf"
    "iiwa tests/data/reference/urdf/iiwa.urdf"
)
if [ -f "$G1_URDF" ]; then ROBOTS+=("g1 $G1_URDF"); else log "example-robot-data has no $G1_URDF; g1 skipped"; fi

RESULTS=()
COUNTS=()
LOAD0=$(cut -d' ' -f1-3 /proc/loadavg)
for entry in "${ROBOTS[@]}"; do
    name=${entry%% *}
    urdf=${entry#* }
    case "$urdf" in /*) abs="$urdf" ;; *) abs="$ROOT/$urdf" ;; esac
    dir="$OUT/$name"
    mkdir -p "$dir"
    c="$dir/$name.c"
    h="$dir/$name.h"
    if ! { [ -f "$c" ] && [ "$c" -nt "$SYMDYN" ] && [ "$c" -nt "$abs" ]; }; then
        log "$name: symdyn export --lang c --outputs P,dP,FD"
        t0=$(date +%s.%N)
        "$SYMDYN" export "$abs" --lang c --outputs P,dP,FD -o "$c" > "$dir/export.log" 2>&1 \
            || { cat "$dir/export.log" >&2; exit 1; }
        t1=$(date +%s.%N)
        awk -v a="$t0" -v b="$t1" -v n="$name" 'BEGIN { printf "bench_motion: %s: export took %.1f s\n", n, b - a }' >&2
    fi
    pfx=$(sed -nE 's/^void ([A-Za-z0-9_]+)_inverse_dynamics\(.*/\1/p' "$h" | head -n 1)
    dof=$(sed -nE 's/^#define [A-Z0-9_]+_DOF ([0-9]+)$/\1/p' "$h" | head -n 1)
    [ -n "$pfx" ] && [ -n "$dof" ] || { log "$name: cannot read the entry points from $h"; exit 1; }
    COUNTS+=("$name $(sed -nE 's/^ \*   (inverse_dynamics|inverse_dynamics_derivatives|forward_dynamics): ([0-9]+)\/([0-9]+)\/([0-9]+).*/\1=\2+\3/p' "$c" | tr '\n' ' ')")
    gcc -O2 -c "$c" -o "$dir/symdyn.o"
    cas=()
    objs=()
    if "$PY" bench/casadi_motion.py "$abs" "$name" "$dir" > "$dir/casadi.out" 2>"$dir/casadi.err"; then
        sz=$(grep -oE 'sz_w = [0-9]+' "$dir/${name}_casadi.c" | awk '{print $3}' | sort -n | tail -n 1)
        [ "${sz:-0}" -le 65536 ] || { log "$name: CasADi work array $sz > the driver's"; exit 1; }
        cas_dofs=$(sed -n 's/^casadi_dofs: //p' "$dir/casadi.out")
        gcc -O2 -c "$dir/${name}_casadi.c" -o "$dir/casadi.o"
        cas=(-DCASADI_HEADER="\"$dir/${name}_casadi.h\"" -DCASADI_RNEA="${name}_crnea" -DCASADI_JAC="${name}_cjac")
        objs=("$dir/casadi.o")
    else
        cas_dofs=""
        log "$name: no CasADi code (urdf2casadi takes serial chains only)"
    fi
    gcc -O2 -DSYMDYN_HEADER="\"$h\"" -DSYMDYN_P="${pfx}_inverse_dynamics" -DSYMDYN_DP="${pfx}_inverse_dynamics_derivatives" \
        -DSYMDYN_FD="${pfx}_forward_dynamics" -DSYMDYN_N="$dof" "${cas[@]}" -c bench/motion_main.c -o "$dir/main.o"
    g++ "$dir/main.o" "$dir/symdyn.o" "${objs[@]}" "$PIN_O" "${LIBS[@]}" -lm -o "$dir/motion_bench"
    iters=$ITERS
    [ "$name" = g1 ] && iters=$((ITERS / 4))
    log "$name: timing ($RUNS runs x $iters calls each)"
    "$dir/motion_bench" "$abs" "$name" "$iters" "$RUNS" > "$dir/bench.out"
    pin_dofs=$(sed -n 's/^pin_dofs: //p' "$dir/bench.out")
    sym_dofs=$(sed -nE 's/^ \*   q\[[0-9]+\]: "([^"]*)".*/\1/p' "$h" | tr '\n' ' ' | sed 's/ $//')
    [ "$sym_dofs" = "$pin_dofs" ] || { log "$name: DOF order differs: symdyn [$sym_dofs], Pinocchio [$pin_dofs]"; exit 1; }
    [ -z "$cas_dofs" ] || [ "$cas_dofs" = "$pin_dofs" ] || { log "$name: CasADi's DOF order [$cas_dofs] is not Pinocchio's"; exit 1; }
    RESULTS+=("$(grep '^RESULT ' "$dir/bench.out")")
done

echo
echo "Derivatives of the inverse dynamics and forward dynamics, ns per call (median of $RUNS runs of $ITERS calls; g1 $((ITERS / 4)); $(nproc) cores, $(uname -m); load average at start $LOAD0, at end $(cut -d' ' -f1-3 /proc/loadavg))"
echo "symdyn: generated C, gcc -O2 ($(gcc -dumpfullversion)); Pinocchio: pin $("$PY" -c 'import pinocchio; print(pinocchio.__version__)') computeRNEADerivatives and aba, g++ -O3; CasADi $("$PY" -c 'import casadi; print(casadi.__version__)'): urdf2casadi's RNEA and its Jacobian by casadi.jacobian, CodeGenerator C, gcc -O2"
printf '%s\n' "${RESULTS[@]}" | awk '
BEGIN {
    printf "%-10s %4s %8s | %8s %10s %8s %11s %8s | %8s %8s %8s | %10s %10s %8s\n", "robot", "DOF", "P", "dP", "Pin dRNEA", "speed-up", "CasADi jac", "vs dP", \
        "FD", "Pin aba", "speed-up", "CasADi P", "dP diff", "FD diff"
}
{
    cj = ($10 == "-") ? "-" : sprintf("%.2fx", $10 / $5)
    printf "%-10s %4s %8s | %8s %10s %8s %11s %8s | %8s %8s %8s | %10s %10s %8s\n", $2, $3, $4, $5, $7, sprintf("%.1fx", $7 / $5), $10, cj, \
        $6, $8, sprintf("%.1fx", $8 / $6), $9, $11, $12
}'
echo "(dP diff, FD diff: largest |symdyn - Pinocchio| / (1 + largest |entry|) over 512 states; CasADi's tau and Jacobian against symdyn's P and Pinocchio's: $(printf '%s ' "${RESULTS[@]}" | awk '{for (i = 1; i <= NF; i++) if ($i == "RESULT") printf "%s %s; ", $(i + 1), $(i + 12)}'))"
echo "operation counts (mul+add) of the exported C: $(printf '%s; ' "${COUNTS[@]}")"
