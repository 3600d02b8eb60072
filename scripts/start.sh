#!/usr/bin/env bash
# The main job: set up what is missing, show the PUMA 560's model statistics from the CLI, build the
# WebAssembly package and the page, and serve the page on localhost (PUMA 560 preselected).
#   scripts/start.sh [PORT]        (default 8080; 0 = any free port)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
source scripts/setup.sh --env-only
flock /tmp/symdyn-cargo.lock cargo build --release --bin symdyn
target/release/symdyn stats puma560 --symbolic | sed -n '1,16p'
bash scripts/build-wasm.sh
exec node scripts/serve.mjs "${1:-8080}"
