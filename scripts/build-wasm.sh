#!/usr/bin/env bash
# Build the symdyn WebAssembly package and the static page's build outputs. Idempotent.
#
#   1. wasm-pack build --target web --profile wasm-release --out-dir pkg   (wasm-opt from npm `binaryen` on PATH;
#      LLVM's inlining threshold lowered for this build)
#   2. the package's JS layer from npm/ (entries symdyn.js and symdyn.node.js over the generated glue, now
#      symdyn_glue.js; README; LICENSE-*), init/initSync in symdyn.d.ts, and pkg/package.json (exports map with
#      a "node" condition, metadata)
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

# A lower LLVM inlining threshold than its default (225) for the module: much less code for the same speed in
# Node (docs/benchmarks.md, WebAssembly). This target's builds only; RUSTFLAGS, when set, replaces it.
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="${CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS:-} -C llvm-args=-inline-threshold=100"

# Panic messages carry source paths. rustc writes the standard library's as /rustc/<commit>/... unless the
# rust-src component is installed, when it writes the local copy's path instead; and dependencies' paths are
# under CARGO_HOME. Both are mapped to fixed prefixes so the bytes do not depend on the machine.
RUST_COMMIT=$(rustc -vV | sed -n 's/^commit-hash: //p')
RUST_SYSROOT=$(rustc --print sysroot)
CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS+=" --remap-path-prefix=$RUST_SYSROOT/lib/rustlib/src/rust=/rustc/$RUST_COMMIT"
# cargo gives CARGO_HOME's paths as set (absolute, symlinks not resolved); the resolved form is mapped too
CARGO_HOME_DIR=$(cd "${CARGO_HOME:-$HOME/.cargo}" 2>/dev/null && pwd || echo "${CARGO_HOME:-$HOME/.cargo}")
for d in "$CARGO_HOME_DIR" "$(cd "$CARGO_HOME_DIR" 2>/dev/null && pwd -P)"; do
    [ -n "$d" ] && CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS+=" --remap-path-prefix=$d=/cargo"
done
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS

if [ "${SYMDYN_SKIP_WASM_PACK:-0}" != "1" ]; then
    command -v wasm-pack >/dev/null || { echo "build-wasm.sh: wasm-pack not found (cargo install wasm-pack)" >&2; exit 1; }
    command -v wasm-opt >/dev/null || echo "build-wasm.sh: warning: wasm-opt not on PATH (npm ci installs binaryen)" >&2
    # One cargo/wasm-pack build at a time on this machine.
    if command -v flock >/dev/null; then
        flock /tmp/symdyn-cargo.lock wasm-pack build --target web --profile wasm-release --out-dir pkg
    else
        wasm-pack build --target web --profile wasm-release --out-dir pkg
    fi
fi

[ -f pkg/symdyn_bg.wasm ] || { echo "build-wasm.sh: pkg/symdyn_bg.wasm missing" >&2; exit 1; }

# The package's own JS layer (npm/): the generated glue becomes symdyn_glue.js (internal); npm/symdyn.js is the
# entry (browsers, bundlers), npm/symdyn.node.js the Node entry (loads the wasm on import); the generated
# symdyn.d.ts gets npm/symdyn.init.d.ts for init/initSync and a sentence on free(). Idempotent: with
# SYMDYN_SKIP_WASM_PACK=1 an already patched pkg/ is left as it is.
node --input-type=module - "$ROOT" <<'EOF'
import { readFileSync, writeFileSync, existsSync, copyFileSync } from 'node:fs';
import path from 'node:path';
const root = process.argv[2];
const pkgDir = path.join(root, 'pkg');
const npm = path.join(root, 'npm');
const at = (f) => path.join(pkgDir, f);
const die = (msg) => { console.error(`build-wasm.sh: ${msg}`); process.exit(1); };

// 1. glue -> symdyn_glue.js
const entry = readFileSync(at('symdyn.js'), 'utf8');
if (entry.includes('function __wbg_get_imports')) {
  writeFileSync(at('symdyn_glue.js'), entry.replace(/^\/\* @ts-self-types=.*\*\/\n/, ''));
} else if (!existsSync(at('symdyn_glue.js'))) {
  die('pkg/symdyn.js is neither the wasm-bindgen glue nor accompanied by symdyn_glue.js: rebuild without SYMDYN_SKIP_WASM_PACK');
}
// symdyn_bg.wasm.d.ts: the URL a bundler's file loader gives `import wasmUrl from 'symdyn/symdyn_bg.wasm'`
// (replacing wasm-bindgen's declarations of the raw exports, which nothing imports)
for (const f of ['symdyn.js', 'symdyn.node.js', 'README.md', 'symdyn_bg.wasm.d.ts']) copyFileSync(path.join(npm, f), at(f));
for (const f of ['LICENSE-MIT', 'LICENSE-APACHE']) if (existsSync(path.join(root, f))) copyFileSync(path.join(root, f), at(f));

// 2. types: the package's init/initSync, a sentence on free()
const MARK = '// symdyn: patched by scripts/build-wasm.sh';
let dts = readFileSync(at('symdyn.d.ts'), 'utf8');
if (!dts.includes(MARK)) {
  const cut = dts.indexOf('export type InitInput');
  if (cut < 0) die('pkg/symdyn.d.ts: no "export type InitInput" (wasm-bindgen output changed?)');
  const FREE = '    free(): void;\n    [Symbol.dispose](): void;\n';
  if (!dts.includes(FREE)) die('pkg/symdyn.d.ts: Model.free() not where expected (wasm-bindgen output changed?)');
  dts = dts.slice(0, cut).replace(FREE,
    '    /** Release the model\'s WebAssembly memory; a second call does nothing; any other use afterwards throws "model was freed". */\n' +
    '    free(): void;\n' +
    '    /** The same as `free()`, for `using m = generate(...)` (where the runtime has `Symbol.dispose`). */\n' +
    '    [Symbol.dispose](): void;\n');
  dts = dts.replace('/* eslint-disable */\n', `/* eslint-disable */\n${MARK}\n`) + readFileSync(path.join(npm, 'symdyn.init.d.ts'), 'utf8');
  writeFileSync(at('symdyn.d.ts'), dts);
}
if (/\bstart\(\)/.test(dts)) die('pkg/symdyn.d.ts still declares start()');

// 3. package.json: ES module; Node takes the entry that loads the wasm itself, everything else init()
const file = at('package.json');
const pkg = JSON.parse(readFileSync(file, 'utf8'));
pkg.name ??= 'symdyn';
pkg.type = 'module';
pkg.main = './symdyn.node.js';
pkg.module = './symdyn.js';
pkg.browser = './symdyn.js';
pkg.types = './symdyn.d.ts';
pkg.exports = {
  '.': { types: './symdyn.d.ts', browser: './symdyn.js', node: './symdyn.node.js', default: './symdyn.js' },
  './symdyn_bg.wasm': { types: './symdyn_bg.wasm.d.ts', default: './symdyn_bg.wasm' },
  './symdyn.js': './symdyn.js',
  './package.json': './package.json',
};
const files = ['symdyn_bg.wasm', 'symdyn.js', 'symdyn.node.js', 'symdyn_glue.js', 'symdyn.d.ts', 'symdyn_bg.wasm.d.ts',
  'README.md', 'LICENSE-MIT', 'LICENSE-APACHE'];
pkg.files = files.filter((f) => existsSync(at(f)));
for (const f of ['symdyn.js', 'symdyn.node.js', 'symdyn_glue.js']) if (!pkg.files.includes(f)) die(`pkg/${f} missing`);
pkg.sideEffects = ['./symdyn.js', './symdyn.node.js', './symdyn_glue.js', './snippets/*'];
pkg.description = 'Symbolic dynamic models of robots from URDF (Newton-Euler graph, fully developed and reduced expressions) and fast code in C, Rust, JS/TS, Python and MATLAB, in WebAssembly';
pkg.keywords = ['robotics', 'urdf', 'dynamics', 'inverse-dynamics', 'symbolic', 'code-generation', 'newton-euler', 'webassembly', 'wasm'];
// require('symdyn') needs require() of ES modules: Node 20.19 and 22.12 (`import` alone would run on older ones)
pkg.engines = { node: '^20.19.0 || >=22.12.0' };
pkg.license ??= 'MIT OR Apache-2.0';
// no placeholder addresses in a published package (Cargo.toml's repository is one until the project has its own)
if (/example\.invalid/.test(JSON.stringify(pkg.repository ?? ''))) delete pkg.repository;
if (/example\.invalid/.test(String(pkg.homepage ?? ''))) delete pkg.homepage;
writeFileSync(file, JSON.stringify(pkg, null, 2) + '\n');
EOF

# Copy the package into the page.
rm -rf www/pkg
mkdir -p www/pkg
cp pkg/symdyn.js pkg/symdyn_glue.js pkg/symdyn_bg.wasm pkg/package.json www/pkg/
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
bash "$ROOT/scripts/vendor-page.sh"
