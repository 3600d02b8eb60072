#!/usr/bin/env bash
# scripts/bench.sh — operation counts and generate+reduce times of symdyn next to the published figures of
# SymPyBotics and OpenSYMORO.
#
#   scripts/bench.sh            build release (through the shared cargo lock), then print one table
#   RUNS=5 scripts/bench.sh     time each robot/mode over 5 runs (default 3; the table shows the median)
#
# For each robot/mode it runs `target/release/symdyn stats ROBOT [--symbolic] --json` and prints:
#   developed     addends of all fully developed expressions (phase 2)
#   trig          addends after trigonometric identities were eliminated (phase 3)
#   NE            mul/add of the Newton-Euler graph of P (phase 1)
#   P, H, hG+n    the form chosen for each output (c = closed, r = recursive) and its mul/add
#                 (hG+n: the output h = n + h_G, gravity and Coriolis/centrifugal in one function)
#   ref ...       SymPyBotics / OpenSYMORO mul/add for the same quantity, where published
#   time          median wall-clock seconds of the whole `stats` command (generate + reduce + outputs)
# Counting rule (src/rules/cost.rs): one mul per multiplication/division, one add per addition/subtraction, +-1 free.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
RUNS=${RUNS:-3}
BIN=target/release/symdyn

flock /tmp/symdyn-cargo.lock cargo build --release --bin symdyn >&2

# id | robot argument | --symbolic or "" | ref P | ref H | ref hG+Coriolis   (each "SymPyBotics; SYMORO")
CASES=(
    "puma560 sym|puma560|--symbolic|363/300; 345/296|390/306; 260/187|351/282; 331/273"
    "puma560 num|puma560||257/182; 251/191|257/172; 175/111|-"
    "stanford sym|stanford|--symbolic|437/360 (symbolic)|-|-"
    "stanford num|stanford||323/243 (numeric)|-|-"
    "rx90 sym|rx90|--symbolic|344/284; 343/300|-|-"
    "ur5 num|tests/data/reference/urdf/ur5.urdf||-|-|-"
    "panda_arm num|tests/data/reference/urdf/panda_arm.urdf||-|-|-"
    "iiwa num|tests/data/reference/urdf/iiwa.urdf||-|-|-"
    # the same robots with every link frame turned about its joint axis and shifted along it (issue 13)
    "puma560 rf num|tests/data/reframed/puma560.urdf||-|-|-"
    "ur5 rf num|tests/data/reframed/ur5.urdf||-|-|-"
    "panda_arm rf num|tests/data/reframed/panda_arm.urdf||-|-|-"
    "iiwa rf num|tests/data/reframed/iiwa.urdf||-|-|-"
    "puma560 rf sym|tests/data/reframed/puma560.urdf|--symbolic|-|-|-"
    "puma560 base|puma560|--symbolic --base-params|-|-|-"
    "puma560 rf base|tests/data/reframed/puma560.urdf|--symbolic --base-params|-|-|-"
)

now_ns() { date +%s%N; }

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

printf '%-17s %9s %7s %9s %12s %12s %12s %-18s %-18s %-18s %7s\n' \
    "robot/mode" developed trig "NE" "P" "H" "hG+n" "ref P" "ref H" "ref hG+C" "time s"
printf '%s\n' "$(printf '%.0s-' {1..160})"
for c in "${CASES[@]}"; do
    IFS='|' read -r id robot flag refp refh refg <<<"$c"
    times=()
    for ((i = 0; i < RUNS; i++)); do
        t0=$(now_ns)
        # shellcheck disable=SC2086
        "$BIN" stats "$robot" $flag --json >"$TMP/stats.json"
        t1=$(now_ns)
        times+=("$(( (t1 - t0) / 1000000 ))")
    done
    median_ms=$(printf '%s\n' "${times[@]}" | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
    python3 - "$TMP/stats.json" "$id" "$refp" "$refh" "$refg" "$median_ms" <<'EOF'
import json, sys
path, id_, refp, refh, refg, ms = sys.argv[1:]
d = json.load(open(path))
phase = {p["phase"]: p["counts"] for p in d["phases"]}
outs = {o["output"]: o for o in d["outputs"]}
def chosen(name):
    o = outs[name]
    return o["chosen"][0], o[o["chosen"]]
def fmt(name):
    f, c = chosen(name)
    return f"{f} {c['mul']}/{c['add']}"
hgn = fmt("h")  # h = n + h_G in one function (P at q'' = 0)
ne = d["newton_euler"]
print(f"{id_:<17} {phase['developed']['addends']:>9} {phase['trig']['addends']:>7} "
      f"{str(ne['mul']) + '/' + str(ne['add']):>9} {fmt('P'):>12} {fmt('H'):>12} {hgn:>12} "
      f"{refp:<18} {refh:<18} {refg:<18} {int(ms) / 1000:>7.2f}")
EOF
done
echo
echo "forms: c = closed (reduced expressions, factored), r = recursive (customised Newton-Euler)."
echo "ref: SymPyBotics; OpenSYMORO (PUMA 560 in modified DH). Stanford: one published figure per mode."
echo "rf: tests/data/reframed (every link frame turned about its joint axis and shifted along it); base: symbolic in base parameters."
echo "time: median of $RUNS runs of 'symdyn stats ROBOT [--symbolic] --json' (generate + reduce + both output forms)."
