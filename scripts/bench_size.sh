#!/usr/bin/env bash
# scripts/bench_size.sh — from URDF to C code, by robot size: native CLI, wasm in Node, the page, against
# Pinocchio's model build; prints one markdown table with the targets of issue 9.
#
#   scripts/bench_size.sh [N]        N timed runs per robot and measurement (default 5; or $BENCH_N)
#
# Robots: planar2r, puma560 (bundled), ur5, panda_arm, iiwa, solo12, g1, tiago_dual (tests/data/reference/urdf);
# $BENCH_ROBOTS="ur5 g1" measures a subset. For each robot:
#   DOF           from the exported header (cross-checked with the wasm model and Pinocchio's nv)
#   native        `target/release/symdyn export ROBOT --lang c -o FILE`, whole process, median of N after one
#                 warm-up (hyperfine if installed, else a loop with `date +%s%N`); peak RSS of the warm-up run
#                 (`/usr/bin/time -f %M`; Debian's `time` package is installed if missing)
#   wasm          generate + exportModel(model, 'c') through pkg/symdyn.js in a fresh Node process per robot,
#                 median of N after the cold call and $WASM_WARMUP (default 5) warm-up calls; wasm
#                 memory.buffer.byteLength after
#   page          headless Chromium (playwright-core, /usr/bin/chromium), www/ served by `node scripts/serve.mjs 0`:
#                 upload of the URDF through #file-input until the new model's download buttons are on the page
#                 (summary) and, where the page marks it, #downloads[data-ready="true"] (downloads), median of up
#                 to N uploads ($BENCH_NO_PAGE=1 skips it; see scripts/bench_size.mjs for PAGE_READY_SELECTOR,
#                 PAGE_DOWNLOAD_SELECTOR, PAGE_TIMEOUT_MS, PAGE_REPEAT_MAX_MS)
#   Pinocchio     pinocchio.buildModelFromUrdf + createData (venv of scripts/pyenv.sh), median of N in one
#                 process, run right after the native runs of the same robot; ratios symdyn / Pinocchio
# Builds first (cargo build --release under the shared cargo lock, then, when pkg/ is older than src/, Cargo.*,
# npm/ or the script, scripts/build-wasm.sh, which takes the lock itself); SYMDYN_BENCH_NO_BUILD=1 uses
# target/release/symdyn and pkg/ as they are.
# A benchmark, not a test: scripts/test.sh does not run it.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
# shellcheck source=/dev/null
source scripts/setup.sh --env-only
N="${1:-${BENCH_N:-5}}"
[[ "$N" =~ ^[1-9][0-9]*$ ]] || { echo "bench_size: N must be a positive integer, not '$N'" >&2; exit 2; }
log() { echo "bench_size: $*" >&2; }

ALL_ROBOTS=(planar2r puma560 ur5 panda_arm iiwa solo12 g1 tiago_dual)
read -r -a ROBOTS <<< "${BENCH_ROBOTS:-${ALL_ROBOTS[*]}}"
# the CLI argument (bundled name or URDF path) and the URDF file (Pinocchio, the page) of each robot
cli_arg() { case "$1" in planar2r|puma560) echo "$1" ;; *) echo "tests/data/reference/urdf/$1.urdf" ;; esac; }
urdf_file() { case "$1" in planar2r|puma560) echo "robots/$1.urdf" ;; *) echo "tests/data/reference/urdf/$1.urdf" ;; esac; }
for r in "${ROBOTS[@]}"; do
    [ -f "$(urdf_file "$r")" ] || { log "no URDF for '$r' ($(urdf_file "$r"))"; exit 2; }
done

# --- tools ---
if [ ! -x /usr/bin/time ]; then
    log "installing Debian's time package (/usr/bin/time)"
    if [ "$(id -u)" = 0 ]; then apt-get install -y -qq time >&2; else sudo apt-get install -y -qq time >&2; fi
fi
PY=$(bash scripts/pyenv.sh 2>/dev/null | tail -n 1)
[ -x "$PY" ] || { log "no Pinocchio venv (scripts/pyenv.sh)"; exit 1; }
SYMDYN="$ROOT/target/release/symdyn"
if [ "${SYMDYN_BENCH_NO_BUILD:-0}" != "1" ]; then
    flock /tmp/symdyn-cargo.lock cargo build --release --quiet --bin symdyn >&2 \
        || log "warning: cargo build --release failed; using the existing binary"
    # wasm-pack only when pkg/ is older than what it is built from (it also replaces www/pkg/)
    if [ ! -f pkg/symdyn_bg.wasm ] || [ ! -f www/pkg/symdyn_bg.wasm ] \
        || [ -n "$(find src Cargo.toml Cargo.lock npm scripts/build-wasm.sh -newer pkg/symdyn_bg.wasm -print -quit 2>/dev/null)" ]; then
        bash scripts/build-wasm.sh >/dev/null 2>"${TMPDIR:-/tmp}/bench_size_wasm_build.log" \
            || log "warning: scripts/build-wasm.sh failed (${TMPDIR:-/tmp}/bench_size_wasm_build.log); using the existing pkg/ and www/pkg/"
    fi
fi
[ -x "$SYMDYN" ] || { log "$SYMDYN missing"; exit 1; }
[ -f pkg/symdyn_bg.wasm ] || { log "pkg/symdyn_bg.wasm missing (scripts/build-wasm.sh)"; exit 1; }
if [ -n "$(find src Cargo.toml -newer pkg/symdyn_bg.wasm -print -quit)" ]; then
    log "warning: sources changed after pkg/ was built"
fi

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
RES="$TMP/results.jsonl"
: > "$RES"
now_ns() { date +%s%N; }
json_str() { "$PY" -c 'import json, sys; print(json.dumps(sys.argv[1]))' "$1"; }

# times_ms CMD...: N runs of CMD (stdout to /dev/null), one number (ms) per line
if command -v hyperfine >/dev/null; then
    TIMER="hyperfine --shell=none"
    times_ms() {
        hyperfine --shell=none --style none --runs "$N" --export-json "$TMP/hf.json" -- "$(printf '%q ' "$@")" >/dev/null 2>&1 || return 1
        "$PY" -c 'import json, sys; [print(t * 1000) for t in json.load(open(sys.argv[1]))["results"][0]["times"]]' "$TMP/hf.json"
    }
else
    TIMER="date +%s%N around each run"
    times_ms() {
        local i t0 t1
        for ((i = 0; i < N; i++)); do
            t0=$(now_ns)
            "$@" >/dev/null 2>>"$TMP/err" || return 1
            t1=$(now_ns)
            awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f\n", (b - a) / 1e6 }'
        done
    }
fi
median() { sort -g | awk '{ a[NR] = $1 } END { if (NR == 0) print "null"; else if (NR % 2) print a[(NR + 1) / 2]; else print (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
list() { paste -sd, -; }

LOAD0=$(cut -d' ' -f1-3 /proc/loadavg)
HELP_MS=$(times_ms "$SYMDYN" help | median)
VERSION="$(git rev-parse --short HEAD)$(git diff --quiet -- src Cargo.toml || echo ' + uncommitted changes in src/')"

for r in "${ROBOTS[@]}"; do
    arg=$(cli_arg "$r")
    urdf=$(urdf_file "$r")
    out="$TMP/$r.c"
    hdr="$TMP/$r.h"
    log "$r: native"
    # warm-up run, measured for peak memory
    if /usr/bin/time -f %M -o "$TMP/mem" "$SYMDYN" export "$arg" --lang c -o "$out" >/dev/null 2>"$TMP/err" \
        && ts=$(times_ms "$SYMDYN" export "$arg" --lang c -o "$out"); then
        dof=$(sed -nE 's/^#define [A-Za-z0-9_]+_DOF ([0-9]+)$/\1/p' "$hdr" | head -n 1)
        echo "{\"robot\": \"$r\", \"kind\": \"native\", \"ok\": true, \"dof\": ${dof:-null}, \"ms\": [$(list <<<"$ts")], \"median_ms\": $(median <<<"$ts"), \"peak_kb\": $(tail -n 1 "$TMP/mem")}" >> "$RES"
    else
        echo "{\"robot\": \"$r\", \"kind\": \"native\", \"ok\": false, \"error\": $(json_str "$(grep -v '^Command exited' "$TMP/err" | tail -n 2)")}" >> "$RES"
        rm -f "$out"
    fi
    log "$r: Pinocchio"
    "$PY" scripts/bench_size.py pin "$r" "$urdf" "$N" >> "$RES" || log "$r: Pinocchio failed"
    log "$r: wasm (Node)"
    node scripts/bench_size.mjs wasm "$r" "$([ "$arg" = "$r" ] && echo "$r" || echo "$urdf")" "$N" \
        "$([ -f "$out" ] && echo "$out")" >> "$RES" \
        || echo "{\"robot\": \"$r\", \"kind\": \"wasm\", \"ok\": false, \"error\": \"node exited with status $?\"}" >> "$RES"
done

if [ "${BENCH_NO_PAGE:-0}" != "1" ]; then
    log "page (headless Chromium): ${ROBOTS[*]}"
    pairs=()
    for r in "${ROBOTS[@]}"; do pairs+=("$r=$(urdf_file "$r")"); done
    node scripts/bench_size.mjs page "$N" "${pairs[@]}" >> "$RES" || log "warning: the page benchmark failed"
fi

{
    echo "{\"kind\": \"meta\", \"n\": $N, \"page_runs\": $N, \"page_repeat_max_ms\": ${PAGE_REPEAT_MAX_MS:-10000}, \"wasm_warmup\": ${WASM_WARMUP:-5}, \"timer\": $(json_str "$TIMER"),"
    echo " \"help_ms\": $HELP_MS, \"node\": \"$(node --version)\", \"pin_version\": \"$("$PY" -c 'import pinocchio; print(pinocchio.__version__)')\","
    echo " \"cores\": $(nproc), \"load_start\": \"$LOAD0\", \"load_end\": \"$(cut -d' ' -f1-3 /proc/loadavg)\", \"version\": $(json_str "$VERSION")}"
} | tr -d '\n' >> "$RES"
echo >> "$RES"
[ -n "${BENCH_SIZE_JSON:-}" ] && cp "$RES" "$BENCH_SIZE_JSON"
"$PY" scripts/bench_size.py table "$RES"
