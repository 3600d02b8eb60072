#!/usr/bin/env bash
# scripts/refresh-pkg.sh — rebuild the committed WebAssembly package pkg/ from the sources and stamp it.
#
#   bash scripts/refresh-pkg.sh            wasm-pack build (scripts/build-wasm.sh) + pkg/BUILD-STAMP
#   bash scripts/refresh-pkg.sh --commit   the same, then commits pkg/ (and nothing else)
#
# Run it after changing anything the wasm build reads (src/, Cargo.toml, Cargo.lock, robots/, npm/,
# scripts/build-wasm.sh, LICENSE-*, the binaryen version): scripts/test.sh fails until pkg/ matches the sources,
# and scripts/start.sh serves the committed pkg/ only while its stamp matches (otherwise it compiles wasm-pack
# and wasm-bindgen-cli, ~10 minutes on a fresh machine, and builds). Installs what the build needs first.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

commit=0
case "${1:-}" in
    --commit) commit=1 ;;
    "") ;;
    *) sed -n '2,10p' "$0" >&2; exit 2 ;;
esac

bash scripts/setup.sh --wasm
# shellcheck source=scripts/setup.sh
source scripts/setup.sh --env-only

bash scripts/build-wasm.sh          # takes /tmp/symdyn-cargo.lock itself
rm -f pkg/.gitignore                # wasm-pack writes "*" there; pkg/ is tracked
bash scripts/pkg-stamp.sh write

if [ "$commit" = 1 ]; then
    # pkg/ only; retry while another git command holds the index lock
    for i in $(seq 1 30); do
        if git add --all -- pkg && { git diff --cached --quiet -- pkg || git commit -q -m "pkg: refresh the committed WebAssembly package ($(bash scripts/pkg-stamp.sh hash | cut -c1-12))" -- pkg; }; then
            git log -1 --format='committed %h %s' -- pkg
            exit 0
        fi
        [ -e .git/index.lock ] || { echo "refresh-pkg.sh: git commit failed" >&2; exit 1; }
        sleep 2
    done
    echo "refresh-pkg.sh: .git/index.lock stayed locked; commit pkg/ yourself: git add --all -- pkg && git commit -m 'pkg: refresh' -- pkg" >&2
    exit 1
fi
echo "pkg/ refreshed; commit it: git add --all -- pkg && git commit -m 'pkg: refresh' -- pkg   (or rerun with --commit)"
