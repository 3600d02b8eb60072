#!/usr/bin/env bash
# The main job: serve the page on localhost, then show the PUMA 560's model statistics
# from the CLI; the page stays up until Ctrl-C.
#   scripts/start.sh [PORT]        (default 8080; 0 = any free port)
#
# Installs only what the main job needs (scripts/setup.sh --main: the npm devDependencies the page vendors).
# The page uses the committed WebAssembly package pkg/ when pkg/BUILD-STAMP matches the sources
# (scripts/pkg-stamp.sh); only when it does not is pkg/ rebuilt, which installs wasm-pack and wasm-bindgen-cli
# (~10 minutes of cargo install on a fresh machine). The page is served before the CLI is compiled (1-2 minutes
# on a fresh machine), so it is up within a minute or so; everything the tests need is installed by
# scripts/test.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
PORT="${1:-8080}"
T0=$(date +%s)
since() { echo "$(( $(date +%s) - T0 ))s"; }

bash scripts/setup.sh --main
# shellcheck source=scripts/setup.sh
source scripts/setup.sh --env-only

if bash scripts/pkg-stamp.sh matches; then
    echo "start: pkg/ (committed WebAssembly package) matches the sources: serving it as built"
    SYMDYN_SKIP_WASM_PACK=1 bash scripts/build-wasm.sh
else
    echo "start: pkg/ does not match the sources (pkg/BUILD-STAMP): building it; this installs wasm-pack and"
    echo "start: wasm-bindgen-cli when missing (~10 minutes on a fresh machine). Refresh the committed one with:"
    echo "start:     bash scripts/refresh-pkg.sh --commit"
    bash scripts/setup.sh --wasm
    bash scripts/build-wasm.sh
fi

# The page first: the server runs in the background until this script ends (Ctrl-C).
READY=$(mktemp)
rm -f "$READY"
SYMDYN_SERVE_READY_FILE="$READY" node scripts/serve.mjs "$PORT" &
SERVER=$!
trap 'kill "$SERVER" 2>/dev/null || true; rm -f "$READY"' EXIT
trap 'exit 130' INT TERM
for _ in $(seq 1 100); do
    [ -s "$READY" ] && break
    kill -0 "$SERVER" 2>/dev/null || { wait "$SERVER" || exit $?; exit 1; }
    sleep 0.1
done
[ -s "$READY" ] || { echo "start: the page server did not start" >&2; exit 1; }
URL=$(cat "$READY")
echo "start: page up at $URL after $(since); now the CLI (cargo build --release, 1-2 minutes on a fresh machine)"

# Then the CLI.
flock /tmp/symdyn-cargo.lock cargo build --release --bin symdyn
"${CARGO_TARGET_DIR:-target}/release/symdyn" stats puma560 --symbolic | sed -n '1,16p'

echo "start: the page is at $URL (Ctrl-C stops it)"
wait "$SERVER"
