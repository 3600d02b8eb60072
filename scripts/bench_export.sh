#!/usr/bin/env bash
# scripts/bench_export.sh — wall time of `symdyn export ROBOT --lang c` (whole process, the C file and its header
# written), an older binary and this one alternating run by run, so both see the same load; one markdown table.
#
#   scripts/bench_export.sh OLD_SYMDYN [N]     N runs of each binary per robot (default 5; or $BENCH_N)
#
# OLD_SYMDYN: another symdyn binary (e.g. `cp target/release/symdyn /tmp/symdyn-old` before a change); the new
# one is target/release/symdyn (built first under the shared cargo lock unless SYMDYN_BENCH_NO_BUILD=1).
# Robots: puma560 (robots/), ur5, iiwa, panda_arm, g1, tiago_dual (tests/data/reference/urdf); $BENCH_ROBOTS="ur5
# g1" measures a subset. Columns: the median and the runs of each binary in ms, the speed-up of the medians, the
# target, and the 1-minute load average before and after the robot's runs (a 2-core machine at load 2 doubles
# wall times: read the ratios). A benchmark, not a test: scripts/test.sh does not run it.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
log() { echo "bench_export: $*" >&2; }
OLD="${1:-}"
[ -n "$OLD" ] && [ -x "$OLD" ] || { log "usage: scripts/bench_export.sh OLD_SYMDYN [N] (an executable)"; exit 2; }
N="${2:-${BENCH_N:-5}}"
[[ "$N" =~ ^[1-9][0-9]*$ ]] || { log "N must be a positive integer, not '$N'"; exit 2; }
NEW="$ROOT/target/release/symdyn"
if [ "${SYMDYN_BENCH_NO_BUILD:-0}" != "1" ]; then
    flock /tmp/symdyn-cargo.lock cargo build --release --quiet --bin symdyn
fi
[ -x "$NEW" ] || { log "$NEW missing"; exit 1; }

read -r -a ROBOTS <<< "${BENCH_ROBOTS:-puma560 ur5 iiwa panda_arm g1 tiago_dual}"
urdf() { case "$1" in puma560|stanford|rx90|planar2r) echo "robots/$1.urdf" ;; *) echo "tests/data/reference/urdf/$1.urdf" ;; esac; }
target() { case "$1" in g1) echo 100 ;; tiago_dual) echo 500 ;; *) echo 20 ;; esac; }
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
load() { cut -d' ' -f1 /proc/loadavg; }
# one run: wall ms of the whole process (its output checked, so a failing run is not a fast one)
run_ms() {
    local bin="$1" file="$2" out="$3" t0 t1
    t0=$(date +%s%N)
    "$bin" export "$file" --lang c -o "$out" > /dev/null 2>&1 || { log "$bin failed on $file"; exit 1; }
    t1=$(date +%s%N)
    echo $(( (t1 - t0) / 1000000 ))
}
median() { printf '%s\n' "$@" | sort -n | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

echo "| robot | before ms (median; runs) | after ms (median; runs) | speed-up | target ms | load |"
echo "|---|---|---|---|---|---|"
for r in "${ROBOTS[@]}"; do
    f="$(urdf "$r")"
    [ -f "$f" ] || { log "no URDF for '$r' ($f)"; exit 2; }
    l0=$(load)
    # one warm-up each (page cache), then old and new alternating
    run_ms "$OLD" "$f" "$WORK/old.c" > /dev/null
    run_ms "$NEW" "$f" "$WORK/new.c" > /dev/null
    old=() new=()
    for _ in $(seq "$N"); do
        old+=("$(run_ms "$OLD" "$f" "$WORK/old.c")")
        new+=("$(run_ms "$NEW" "$f" "$WORK/new.c")")
    done
    mo=$(median "${old[@]}") mn=$(median "${new[@]}")
    ratio=$(awk -v a="$mo" -v b="$mn" 'BEGIN {printf (b > 0 ? "%.1f×" : "-"), a / b}')
    echo "| $r | $mo; ${old[*]} | $mn; ${new[*]} | $ratio | $(target "$r") | $l0 → $(load) |"
done
