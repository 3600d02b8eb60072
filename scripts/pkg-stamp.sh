#!/usr/bin/env bash
# scripts/pkg-stamp.sh — the committed WebAssembly package (pkg/) and the sources it was built from.
#
# pkg/ is kept in git so that the main job (scripts/start.sh) can serve the page without wasm-pack and
# wasm-bindgen-cli (compiling those two with `cargo install` takes ~10 minutes on a fresh machine).
# pkg/BUILD-STAMP records a hash of everything the build reads, and the toolchain that built it.
#
#   scripts/pkg-stamp.sh hash            print the hash of the build's inputs (the sources now)
#   scripts/pkg-stamp.sh write           write pkg/BUILD-STAMP for the pkg/ just built (refresh-pkg.sh does it)
#   scripts/pkg-stamp.sh matches [DIR]   exit 0 when DIR/BUILD-STAMP (default pkg/) is the hash of the sources now
#   scripts/pkg-stamp.sh verify OLD NEW  the test (scripts/test.sh): OLD is the pkg/ the tree had before the test
#                                        run (in CI: the committed one), NEW the one scripts/build-wasm.sh just
#                                        built from the sources; fails unless OLD's stamp is the hash of the
#                                        sources and OLD's files equal NEW's (see verify below)
#
# Inputs hashed (what `wasm-pack build` and build-wasm.sh's package steps read): Cargo.toml, Cargo.lock, src/,
# robots/ (include_str!), npm/, scripts/build-wasm.sh, LICENSE-*, and the binaryen (wasm-opt) version pinned in
# package-lock.json. The toolchain (rustc, wasm-pack, wasm-opt) is recorded in the stamp but not hashed, so that a
# newcomer with another rustc still uses the committed pkg/.
#
# To refresh pkg/ after changing any input:   scripts/refresh-pkg.sh   (then commit pkg/; --commit does it)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

STAMP_NAME=BUILD-STAMP
REFRESH="bash scripts/refresh-pkg.sh --commit"
INPUT_PATHS=(Cargo.toml Cargo.lock src robots npm scripts/build-wasm.sh LICENSE-MIT LICENSE-APACHE)

binaryen_version() {
    node -e 'const l = require(process.argv[1]); process.stdout.write(String(((l.packages || {})["node_modules/binaryen"] || {}).version || "none"))' \
        "$ROOT/package-lock.json" 2>/dev/null || echo none
}

inputs_hash() {
    local p existing=()
    for p in "${INPUT_PATHS[@]}"; do [ -e "$p" ] && existing+=("$p"); done
    {
        find "${existing[@]}" -type f -print0 | LC_ALL=C sort -z | xargs -0 sha256sum
        echo "binaryen $(binaryen_version)"
    } | sha256sum | cut -d' ' -f1
}

toolchain() {
    echo "rustc: $(rustc -V 2>/dev/null || echo none)"
    echo "wasm-pack: $(wasm-pack --version 2>/dev/null | head -n1 || echo none)"
    echo "wasm-opt: $(PATH="$ROOT/node_modules/.bin:$PATH" wasm-opt --version 2>/dev/null | head -n1 || echo none)"
}

stamp_field() { # stamp_field FILE KEY
    sed -n "s/^$2: //p" "$1" 2>/dev/null | head -n1
}

cmd=${1:-}
case "$cmd" in
hash)
    inputs_hash
    ;;
write)
    [ -f pkg/symdyn_bg.wasm ] || { echo "pkg-stamp.sh: pkg/symdyn_bg.wasm missing: run scripts/build-wasm.sh first" >&2; exit 1; }
    {
        echo "# Written by scripts/refresh-pkg.sh: pkg/ was built from sources with this inputs hash"
        echo "# (scripts/pkg-stamp.sh hash). scripts/start.sh serves pkg/ as is when it matches; scripts/test.sh"
        echo "# fails when it does not, or when pkg/ differs from a fresh build. Refresh: $REFRESH"
        echo "inputs: $(inputs_hash)"
        toolchain
    } >"pkg/$STAMP_NAME"
    echo "pkg/$STAMP_NAME: inputs $(stamp_field "pkg/$STAMP_NAME" inputs)"
    ;;
matches)
    dir=${2:-pkg}
    want=$(stamp_field "$dir/$STAMP_NAME" inputs)
    [ -n "$want" ] && [ -f "$dir/symdyn_bg.wasm" ] && [ "$want" = "$(inputs_hash)" ]
    ;;
verify)
    old=${2:?usage: pkg-stamp.sh verify OLD NEW}
    new=${3:?usage: pkg-stamp.sh verify OLD NEW}
    fail() {
        echo
        echo "pkg-stamp.sh: FAILED: the committed pkg/ does not match the sources: $*" >&2
        echo "pkg-stamp.sh: refresh it with one command (builds, stamps and commits pkg/ only):" >&2
        echo "    $REFRESH" >&2
        exit 1
    }
    [ -d "$old" ] || fail "there was no pkg/ before the build"
    [ -f "$old/$STAMP_NAME" ] || fail "pkg/$STAMP_NAME is missing"
    have=$(stamp_field "$old/$STAMP_NAME" inputs)
    now=$(inputs_hash)
    if [ "$have" != "$now" ]; then
        fail "pkg/$STAMP_NAME says inputs $have, the sources now hash to $now (one of ${INPUT_PATHS[*]} or the binaryen version changed since pkg/ was built)"
    fi
    echo "stamp: inputs $now = the hash of the sources"
    # The .wasm is compared byte for byte when this machine's toolchain is the one that built pkg/ (the build is
    # deterministic here: two builds from the same sources give identical bytes, checked when this was written;
    # build-wasm.sh maps the paths in panic messages to fixed prefixes, so the checkout's place, CARGO_HOME and
    # whether rust-src is installed do not change them).
    # Another rustc compiles other bytes, so then the .wasm is compared by the names and kinds of its imports
    # and exports (what the JS glue relies on), and that is said.
    same_toolchain=1
    for key in rustc; do
        a=$(stamp_field "$old/$STAMP_NAME" "$key")
        b=$(toolchain | sed -n "s/^$key: //p")
        if [ "$a" != "$b" ]; then
            same_toolchain=0
            echo "note: pkg/ was built with $key '$a', this machine has '$b': .wasm compared structurally, not byte for byte"
        fi
    done
    SAME_TOOLCHAIN=$same_toolchain node --input-type=module - "$old" "$new" "$STAMP_NAME" <<'EOF' || fail "see the differences above"
import { readFileSync, readdirSync, statSync } from 'node:fs';
import path from 'node:path';
const [oldDir, newDir, stampName] = process.argv.slice(2);
// wasm-pack writes pkg/.gitignore ("*"); refresh-pkg.sh removes it; the stamp is not a build output
const skip = new Set(['.gitignore', stampName]);
const list = (dir, rel = '') => readdirSync(path.join(dir, rel)).flatMap((f) => {
  const r = rel ? `${rel}/${f}` : f;
  if (skip.has(r)) return [];
  return statSync(path.join(dir, r)).isDirectory() ? list(dir, r) : [r];
}).sort();
const a = list(oldDir), b = list(newDir);
const bad = [];
for (const f of a) if (!b.includes(f)) bad.push(`${f}: in the committed pkg/, not in a fresh build`);
for (const f of b) if (!a.includes(f)) bad.push(`${f}: in a fresh build, not in the committed pkg/`);
const sameToolchain = process.env.SAME_TOOLCHAIN === '1';
const shape = (buf) => {
  const m = new WebAssembly.Module(buf);
  return JSON.stringify({ imports: WebAssembly.Module.imports(m), exports: WebAssembly.Module.exports(m) });
};
let bytes = 0, structural = 0;
for (const f of a.filter((f) => b.includes(f))) {
  const x = readFileSync(path.join(oldDir, f)), y = readFileSync(path.join(newDir, f));
  if (f.endsWith('.wasm') && !sameToolchain) {
    structural++;
    if (shape(x) !== shape(y)) bad.push(`${f}: imports/exports differ from a fresh build`);
  } else {
    bytes++;
    if (!x.equals(y)) bad.push(`${f}: differs from a fresh build (committed ${x.length} bytes, fresh ${y.length})`);
  }
}
if (bad.length) {
  for (const l of bad) console.error(`  ${l}`);
  process.exit(1);
}
console.log(`pkg/: ${bytes} files identical byte for byte to a fresh build` +
  (structural ? `, ${structural} .wasm with identical imports and exports (other toolchain)` : ''));
EOF
    ;;
*)
    sed -n '2,20p' "$0" >&2
    exit 2
    ;;
esac
