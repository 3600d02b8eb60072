#!/usr/bin/env bash
# Time per call of symdyn's generated C inverse dynamics (gcc -O2) against Pinocchio's native rnea
# (pin 4.1.0 wheel, C++), same random states, one run; check that they agree on tau.
#
#   scripts/bench_rnea.sh                 robots: ur5, panda_arm, iiwa (tests/data/reference/urdf),
#                                         puma560 (robots/), g1 29-DOF humanoid (example-robot-data)
#
# Environment: BENCH_ITERS (calls per timing run, default 1000000; g1 gets a quarter), BENCH_RUNS (runs,
# median taken, default 7), SYMDYN_BENCH_NO_BUILD=1 (don't `cargo build --release`), G1_MAX_ADDENDS (default
# 500000, symdyn's default budget: try the g1 closed form with that budget; 0 skips the attempt),
# BENCH_BASELINE=path/to/another/symdyn (its C for each robot timed in the same runs, e.g. a build of an older
# commit: the table gains its ns/call and the speed-up of this symdyn's code over it), BENCH_ARITHMETIC=1 (the
# baseline is this symdyn's C with its sine-and-cosine kernel call replaced by copies of the angles: the time of
# the arithmetic alone, so "this vs base" is the arithmetic's share; its tau is not the model's).
# Idempotent: the venv (scripts/pyenv.sh) and pip packages are installed once, the Pinocchio object is rebuilt
# only when bench/pin_rnea.cpp changes, the generated C only when the symdyn binary or the URDF changes.
# Work files: target/bench-rnea/.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
ITERS="${BENCH_ITERS:-1000000}"
RUNS="${BENCH_RUNS:-7}"
G1_MAX_ADDENDS="${G1_MAX_ADDENDS:-500000}"
OUT="$ROOT/target/bench-rnea"
mkdir -p "$OUT"
log() { echo "bench_rnea: $*" >&2; }

# --- symdyn binary ---
SYMDYN="$ROOT/target/release/symdyn"
if [ "${SYMDYN_BENCH_NO_BUILD:-0}" != "1" ]; then
    flock /tmp/symdyn-cargo.lock cargo build --release --quiet --bin symdyn \
        || { [ -x "$SYMDYN" ] && log "warning: cargo build failed, using the existing $SYMDYN"; }
fi
[ -x "$SYMDYN" ] || { log "$SYMDYN missing"; exit 1; }

# --- Pinocchio (pin wheel: headers and libraries under site-packages/cmeel.prefix) ---
# shellcheck source=scripts/pin_flags.sh
source scripts/pin_flags.sh

PIN_O="$OUT/pin_rnea.o"
FLAGS_STAMP="$OUT/pin_rnea.flags"
if [ ! -f "$PIN_O" ] || [ bench/pin_rnea.cpp -nt "$PIN_O" ] || [ "$(cat "$FLAGS_STAMP" 2>/dev/null)" != "${CXXFLAGS[*]}" ]; then
    log "compiling bench/pin_rnea.cpp (g++ -O3, Pinocchio headers; ~20 s)"
    g++ "${CXXFLAGS[@]}" -c bench/pin_rnea.cpp -o "$PIN_O"
    echo "${CXXFLAGS[*]}" > "$FLAGS_STAMP"
fi

# --- robots ---
G1_URDF="$PREFIX/share/example-robot-data/robots/g1_description/urdf/g1_29dof_rev_1_0.urdf"
ROBOTS=(
    "ur5 tests/data/reference/urdf/ur5.urdf"
    "panda_arm tests/data/reference/urdf/panda_arm.urdf"
    "iiwa tests/data/reference/urdf/iiwa.urdf"
    "puma560 robots/puma560.urdf"
)
if [ -f "$G1_URDF" ]; then ROBOTS+=("g1 $G1_URDF"); else log "example-robot-data has no $G1_URDF; g1 skipped"; fi

RESULTS=()
NOTES=()
LOAD0=$(cut -d' ' -f1-3 /proc/loadavg)
for entry in "${ROBOTS[@]}"; do
    name=${entry%% *}
    urdf=${entry#* }
    dir="$OUT/$name"
    mkdir -p "$dir"
    c="$dir/$name.c"
    failed="$dir/export.failed"
    iters=$ITERS
    [ "$name" = g1 ] && iters=$((ITERS / 4))
    have_c=0
    if [ -f "$c" ] && [ "$c" -nt "$SYMDYN" ] && [ "$c" -nt "$urdf" ]; then
        have_c=1
    elif [ -f "$failed" ] && [ "$failed" -nt "$SYMDYN" ] && [ "$failed" -nt "$urdf" ] \
         && [ "$(head -n 1 "$failed")" = "max_addends=$G1_MAX_ADDENDS" ]; then
        : # the same binary failed on this robot before
    elif [ "$name" = g1 ] && [ "$G1_MAX_ADDENDS" = 0 ]; then
        :
    else
        rm -f "$c" "$failed"
        log "$name: symdyn export --lang c --outputs P"
        t0=$(date +%s.%N)
        args=(export "$urdf" --lang c --outputs P -o "$c")
        [ "$name" = g1 ] && args+=(--max-addends "$G1_MAX_ADDENDS")
        if (ulimit -v 12000000; "$SYMDYN" "${args[@]}") > "$dir/export.log" 2>&1; then
            have_c=1
        else
            { echo "max_addends=$G1_MAX_ADDENDS"; cat "$dir/export.log"; } > "$failed"
            rm -f "$c"
        fi
        t1=$(date +%s.%N)
        awk -v a="$t0" -v b="$t1" -v n="$name" 'BEGIN { printf "bench_rnea: %s: export took %.1f s\n", n, b - a }' >&2
    fi
    if [ "$have_c" = 1 ]; then
        h="$dir/$name.h"
        fn=$(sed -nE 's/^void ([A-Za-z0-9_]+_inverse_dynamics)\(.*/\1/p' "$h" | head -n 1)
        dof=$(sed -nE 's/^#define [A-Z0-9_]+_DOF ([0-9]+)$/\1/p' "$h" | head -n 1)
        [ -n "$fn" ] && [ -n "$dof" ] || { log "$name: cannot read the entry point from $h"; exit 1; }
        gcc -O2 -c "$c" -o "$dir/symdyn.o"
        base=()
        if [ "${BENCH_ARITHMETIC:-0}" = 1 ]; then
            # the same C without the kernel: `P_trig(N, ang, sn, cs);` becomes copies of the angles
            mkdir -p "$dir/baseline"
            sed -E 's/^( +)([A-Za-z0-9_]+_trig)\(([0-9]+), ang, sn, cs\);$/\1for (int i_ = 0; i_ < \3; i_++) { sn[i_] = ang[i_]; cs[i_] = ang[i_]; }/' \
                "$c" > "$dir/baseline/$name.c"
            grep -q 'sn\[i_\] = ang\[i_\]' "$dir/baseline/$name.c" || { log "$name: no kernel call to replace"; exit 1; }
            cp "$h" "$dir/baseline/"
            gcc -O2 -c "$dir/baseline/$name.c" -o "$dir/baseline/base.o"
            objcopy --redefine-sym "$fn=symdyn_baseline_fn" "$dir/baseline/base.o"
            base=(-DSYMDYN_BASE_FN=symdyn_baseline_fn)
        elif [ -n "${BENCH_BASELINE:-}" ]; then
            # the same robot's C from the other symdyn, its entry point renamed
            mkdir -p "$dir/baseline"
            "$BENCH_BASELINE" export "$urdf" --lang c --outputs P -o "$dir/baseline/$name.c" > "$dir/baseline/export.log" 2>&1
            gcc -O2 -c "$dir/baseline/$name.c" -o "$dir/baseline/base.o"
            objcopy --redefine-sym "$fn=symdyn_baseline_fn" "$dir/baseline/base.o"
            base=(-DSYMDYN_BASE_FN=symdyn_baseline_fn)
        fi
        gcc -O2 -DSYMDYN_HEADER="\"$h\"" -DSYMDYN_FN="$fn" -DSYMDYN_N="$dof" "${base[@]}" -c bench/rnea_main.c -o "$dir/main.o"
        if [ ${#base[@]} -gt 0 ]; then base=("$dir/baseline/base.o"); fi
        g++ "$dir/main.o" "$dir/symdyn.o" "${base[@]}" "$PIN_O" "${LIBS[@]}" -lm -o "$dir/rnea_bench"
        sym_dofs=$(sed -nE 's/^ \*   q\[[0-9]+\]: "([^"]*)".*/\1/p' "$h" | tr '\n' ' ' | sed 's/ $//')
    else
        gcc -O2 -DNO_SYMDYN -c bench/rnea_main.c -o "$dir/main.o"
        g++ "$dir/main.o" "$PIN_O" "${LIBS[@]}" -lm -o "$dir/rnea_bench"
        sym_dofs=""
        NOTES+=("$name: no symdyn C: $(grep -m1 'symdyn:' "$failed" 2>/dev/null | sed 's/^symdyn: //' || echo 'export not attempted (G1_MAX_ADDENDS=0)')")
    fi
    log "$name: timing ($RUNS runs x $iters calls each)"
    case "$urdf" in /*) abs="$urdf" ;; *) abs="$ROOT/$urdf" ;; esac
    "$dir/rnea_bench" "$abs" "$name" "$iters" "$RUNS" "$dir/state0.json" > "$dir/bench.out"
    pin_dofs=$(sed -n 's/^pin_dofs: //p' "$dir/bench.out")
    if [ -n "$sym_dofs" ] && [ "$sym_dofs" != "$pin_dofs" ]; then
        NOTES+=("$name: DOF order differs: symdyn [$sym_dofs], Pinocchio [$pin_dofs]")
    fi
    line=$(grep '^RESULT ' "$dir/bench.out")
    if [ "$have_c" = 0 ]; then
        # Cross-check symdyn's graph form (the Newton-Euler calculating graph, no full development) at one state.
        if gtau=$(timeout 600 "$SYMDYN" eval "$urdf" --state "$dir/state0.json" --from graph 2>"$dir/eval.err"); then
            ptau=$(sed -n 's/^pin_tau0: //p' "$dir/bench.out")
            diff=$(GT="$gtau" PT="$ptau" "$PY" -c '
import json, os
g = json.loads(os.environ["GT"])["tau"]; p = [float(x) for x in os.environ["PT"].split()]
print("%.3g" % max(abs(a - b) for a, b in zip(g, p)))')
            line="$line graph:$diff"
            NOTES+=("$name: symdyn graph form (symdyn eval --from graph) vs Pinocchio at one random state: max |tau diff| $diff")
        fi
    fi
    b=$(grep '^BASELINE ' "$dir/bench.out" || true)
    if [ -n "$b" ]; then
        line="$line base:$(echo "$b" | awk '{print $3}')"
        [ "${BENCH_ARITHMETIC:-0}" = 1 ] \
            || NOTES+=("$name: baseline C vs this C: max |tau diff| $(echo "$b" | awk '{print $4}')")
    fi
    RESULTS+=("$line")
done

# --- table ---
echo
echo "Inverse dynamics, ns per call (median of $RUNS runs of $ITERS calls; g1 $((ITERS / 4)); $(nproc) cores, $(uname -m); load average at start $LOAD0, at end $(cut -d' ' -f1-3 /proc/loadavg))"
echo "symdyn: generated C, gcc -O2 ($(gcc -dumpfullversion)); Pinocchio: pin $("$PY" -c 'import pinocchio; print(pinocchio.__version__)') rnea from libpinocchio_default, driver g++ -O3"
printf '%s\n' "${RESULTS[@]}" | awk -v withbase="${BENCH_BASELINE:+1}" -v arith="${BENCH_ARITHMETIC:-0}" '
BEGIN {
    printf "%-10s %4s %16s %18s %9s %15s", "robot", "DOF", "symdyn C ns/call", "Pinocchio ns/call", "speed-up", "max |tau diff|"
    if (arith) printf " %18s %14s", "arithmetic ns/call", "its share"
    else if (withbase) printf " %18s %14s %14s", "baseline ns/call", "base speed-up", "this vs base"
    printf "\n"
}
{
    sym = $4; pin = $5; d = $6; base = "-"
    for (i = 7; i <= NF; i++) if ($i ~ /^base:/) base = substr($i, 6)
    if (sym == "-") { su = "-"; if ($7 ~ /^graph:/) d = "-" } else su = sprintf("%.2fx", pin / sym)
    printf "%-10s %4s %16s %18s %9s %15s", $2, $3, sym, pin, su, d
    if (arith) {
        if (base == "-" || sym == "-") printf " %18s %14s", "-", "-"
        else printf " %18s %14s", base, sprintf("%.0f %%", 100 * base / sym)
    } else if (withbase) {
        if (base == "-" || sym == "-") printf " %18s %14s %14s", "-", "-", "-"
        else printf " %18s %14s %14s", base, sprintf("%.2fx", pin / base), sprintf("%.2fx", base / sym)
    }
    printf "\n"
}'
for n in "${NOTES[@]}"; do echo "note: $n"; done
