#!/usr/bin/env bash
# Build the symdyn WebAssembly package and the static page's build outputs. Idempotent.
#
#   1. wasm-pack build --target web --release --out-dir pkg   (wasm-opt from npm `binaryen` on PATH)
#   2. patch pkg/package.json so the package works from Node ESM and from a browser without a bundler
#   3. copy pkg/ to www/pkg/ and KaTeX (katex.min.js, katex.min.css, fonts/) to www/vendor/katex/
#   4. print the .wasm size, raw and gzip
#
# Needs: wasm-pack, the wasm32-unknown-unknown target, `npm ci` done (node_modules/binaryen, node_modules/katex).
# Environment: SYMDYN_SKIP_WASM_PACK=1 reuses an existing pkg/ (only steps 2-4).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

# wasm-pack runs wasm-opt if it finds one on PATH; the npm binaryen package provides it.
export PATH="$ROOT/node_modules/.bin:$ROOT/node_modules/binaryen/bin:$PATH"

if [ "${SYMDYN_SKIP_WASM_PACK:-0}" != "1" ]; then
    command -v wasm-pack >/dev/null || { echo "build-wasm.sh: wasm-pack not found (cargo install wasm-pack)" >&2; exit 1; }
    command -v wasm-opt >/dev/null || echo "build-wasm.sh: warning: wasm-opt not on PATH (npm ci installs binaryen)" >&2
    # One cargo/wasm-pack build at a time on this machine.
    if command -v flock >/dev/null; then
        flock /tmp/symdyn-cargo.lock wasm-pack build --target web --release --out-dir pkg
    else
        wasm-pack build --target web --release --out-dir pkg
    fi
fi

[ -f pkg/symdyn_bg.wasm ] || { echo "build-wasm.sh: pkg/symdyn_bg.wasm missing" >&2; exit 1; }

# Patch pkg/package.json: ES module, exports map usable by Node and by import maps / plain browsers.
node --input-type=module - "$ROOT/pkg/package.json" <<'EOF'
import { readFileSync, writeFileSync, existsSync } from 'node:fs';
import path from 'node:path';
const file = process.argv[2];
const dir = path.dirname(file);
const pkg = JSON.parse(readFileSync(file, 'utf8'));
pkg.name ??= 'symdyn';
pkg.type = 'module';
pkg.main = './symdyn.js';
pkg.module = './symdyn.js';
pkg.types = './symdyn.d.ts';
pkg.exports = {
  '.': { types: './symdyn.d.ts', import: './symdyn.js', default: './symdyn.js' },
  './symdyn_bg.wasm': './symdyn_bg.wasm',
  './symdyn.js': './symdyn.js',
  './package.json': './package.json',
};
const files = ['symdyn_bg.wasm', 'symdyn.js', 'symdyn.d.ts', 'symdyn_bg.wasm.d.ts', 'README.md', 'LICENSE-MIT', 'LICENSE-APACHE'];
pkg.files = files.filter((f) => existsSync(path.join(dir, f)));
pkg.sideEffects = ['./snippets/*'];
delete pkg.browser;
writeFileSync(file, JSON.stringify(pkg, null, 2) + '\n');
EOF

# Copy the package into the page.
rm -rf www/pkg
mkdir -p www/pkg
cp pkg/symdyn.js pkg/symdyn_bg.wasm pkg/package.json www/pkg/
for f in symdyn.d.ts symdyn_bg.wasm.d.ts; do [ -f "pkg/$f" ] && cp "pkg/$f" www/pkg/; done
[ -d pkg/snippets ] && cp -r pkg/snippets www/pkg/

# KaTeX for the page (no CDN).
KATEX="$ROOT/node_modules/katex/dist"
[ -f "$KATEX/katex.min.js" ] || { echo "build-wasm.sh: $KATEX/katex.min.js missing (run npm ci)" >&2; exit 1; }
rm -rf www/vendor/katex
mkdir -p www/vendor/katex
cp "$KATEX/katex.min.js" "$KATEX/katex.min.css" www/vendor/katex/
cp -r "$KATEX/fonts" www/vendor/katex/
[ -f "$ROOT/node_modules/katex/LICENSE" ] && cp "$ROOT/node_modules/katex/LICENSE" www/vendor/katex/LICENSE

RAW=$(wc -c < pkg/symdyn_bg.wasm)
GZ=$(gzip -9 -c pkg/symdyn_bg.wasm | wc -c)
awk -v r="$RAW" -v g="$GZ" 'BEGIN { printf "symdyn_bg.wasm: %d bytes raw (%.1f KiB), %d bytes gzip -9 (%.1f KiB)\n", r, r/1024, g, g/1024 }'
echo "pkg/ and www/pkg/ ready; serve the page with: node scripts/serve.mjs"
