#!/usr/bin/env bash
# symdyn wasm (Node) against native: generate + reduce + export C of the PUMA 560 (symbolic, bundled 'puma560')
# and the UR5 (numeric); prints a table (scripts/bench_wasm.mjs) and the .wasm size raw and gzip.
#
#   scripts/bench_wasm.sh [N]      N timed repetitions (default 7)
#
# Both artifacts are built from the same sources first (cargo build --release under the cargo lock, then
# scripts/build-wasm.sh, which takes the lock itself); SYMDYN_BENCH_NO_BUILD=1 uses what is there.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
N="${1:-${BENCH_N:-7}}"
log() { echo "bench_wasm: $*" >&2; }

if [ "${SYMDYN_BENCH_NO_BUILD:-0}" != "1" ]; then
    flock /tmp/symdyn-cargo.lock cargo build --release --quiet --bin symdyn \
        || log "warning: cargo build --release failed; using the existing binary"
    bash scripts/build-wasm.sh >&2 || log "warning: scripts/build-wasm.sh failed; using the existing pkg/"
fi
[ -x target/release/symdyn ] || { log "target/release/symdyn missing"; exit 1; }
[ -f pkg/symdyn_bg.wasm ] || { log "pkg/symdyn_bg.wasm missing (scripts/build-wasm.sh)"; exit 1; }
if [ pkg/symdyn_bg.wasm -ot target/release/symdyn ] && [ -n "$(find src Cargo.toml -newer pkg/symdyn_bg.wasm -print -quit)" ]; then
    log "warning: pkg/ is older than sources the native binary was built from"
fi

node scripts/bench_wasm.mjs "$N"

RAW=$(wc -c < pkg/symdyn_bg.wasm)
GZ=$(gzip -9 -c pkg/symdyn_bg.wasm | wc -c)
awk -v r="$RAW" -v g="$GZ" 'BEGIN { printf "pkg/symdyn_bg.wasm: %d bytes raw (%.1f KiB), %d bytes gzip -9 (%.1f KiB)\n", r, r/1024, g, g/1024 }'
