#!/usr/bin/env bash
# Micro-benchmark of the sine-and-cosine kernel in symdyn's generated C against glibc's sin/cos, 6 and 7 angles
# (gcc -O2, the flags scripts/bench_rnea.sh uses). The kernel is taken from an export of ur5 (the same text
# every C export carries), so this measures what users compile.
#
#   scripts/bench_trig.sh [iters] [runs]        defaults 1000000 15; work files under target/bench-trig/
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
OUT="$ROOT/target/bench-trig"
mkdir -p "$OUT"
SYMDYN="$ROOT/target/release/symdyn"
if [ "${SYMDYN_BENCH_NO_BUILD:-0}" != "1" ]; then
    flock /tmp/symdyn-cargo.lock cargo build --release --quiet --bin symdyn
fi
"$SYMDYN" export tests/data/reference/urdf/ur5.urdf --lang c --outputs P -o "$OUT/ur5.c" > /dev/null
# the kernel: from its comment to the end of the function
awk '/^\/\* Sines and cosines of n angles/ {f=1} f {print} f && /^}$/ {exit}' "$OUT/ur5.c" > "$OUT/trig_kernel.inc"
name=$(sed -nE 's/^static void ([A-Za-z0-9_]+_trig)\(.*/\1/p' "$OUT/trig_kernel.inc")
[ -n "$name" ] || { echo "bench_trig: no kernel in $OUT/ur5.c" >&2; exit 1; }
gcc -O2 -std=c99 -D_POSIX_C_SOURCE=199309L -DTRIG="$name" -I"$OUT" bench/trig_main.c -o "$OUT/trig_bench" -lm
echo "Sine and cosine of n angles, ns per evaluation (gcc -O2 $(gcc -dumpfullversion), $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg))"
"$OUT/trig_bench" "${1:-1000000}" "${2:-15}"
