#!/usr/bin/env bash
# Vendor the page's 3D view into www/vendor/ (no CDN): three.js (the ES module build and the few addons it
# needs: OrbitControls, and the STL/Collada loaders that urdf-loader imports) and urdf-loader, each with its
# licence. index.html maps the bare specifiers to these files with an import map:
#   "three"                  -> ./vendor/three/build/three.module.js   (imports ./three.core.js)
#   "three/examples/jsm/"    -> ./vendor/three/examples/jsm/
#   "urdf-loader"            -> ./vendor/urdf-loader/src/URDFLoader.js
#   "uplot"                  -> ./vendor/uplot/dist/uPlot.esm.js (and dist/uPlot.min.css: the page's plots)
# Needs: npm ci done (node_modules/three, node_modules/urdf-loader: root package.json devDependencies).
# Idempotent; called at the end of scripts/build-wasm.sh, and can be run alone.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
NM="$ROOT/node_modules"
OUT="$ROOT/www/vendor"

for p in three urdf-loader uplot; do
    [ -f "$NM/$p/package.json" ] || { echo "vendor-page.sh: $NM/$p missing (run npm ci)" >&2; exit 1; }
done

copy() { # copy node_modules/<pkg>/<file> to www/vendor/<pkg>/<file>
    local pkg="$1" file="$2"
    [ -f "$NM/$pkg/$file" ] || { echo "vendor-page.sh: $NM/$pkg/$file missing (wrong version of $pkg?)" >&2; exit 1; }
    mkdir -p "$(dirname "$OUT/$pkg/$file")"
    cp "$NM/$pkg/$file" "$OUT/$pkg/$file"
}

rm -rf "$OUT/three" "$OUT/urdf-loader" "$OUT/uplot"

# three.js: MIT
for f in build/three.module.js build/three.core.js \
         examples/jsm/controls/OrbitControls.js \
         examples/jsm/loaders/STLLoader.js examples/jsm/loaders/ColladaLoader.js examples/jsm/loaders/TGALoader.js \
         examples/jsm/loaders/collada/ColladaParser.js examples/jsm/loaders/collada/ColladaComposer.js \
         LICENSE package.json; do
    copy three "$f"
done

# urdf-loader: Apache-2.0 (the npm package ships no licence file: the Apache-2.0 text and a notice)
for f in src/URDFLoader.js src/URDFClasses.js package.json README.md; do
    copy urdf-loader "$f"
done
cp "$ROOT/LICENSE-APACHE" "$OUT/urdf-loader/LICENSE"
URDF_VERSION="$(node -p "require('$NM/urdf-loader/package.json').version")"
cat > "$OUT/urdf-loader/NOTICE" <<NOTICE
urdf-loader $URDF_VERSION (https://github.com/gkjohnson/urdf-loaders), Copyright (c) Garrett Johnson,
licensed under the Apache License, Version 2.0 (LICENSE in this folder). Copied unmodified from the npm package
by scripts/vendor-page.sh.
NOTICE

# uPlot: MIT (the plots of the page)
for f in dist/uPlot.esm.js dist/uPlot.min.css LICENSE package.json; do
    copy uplot "$f"
done

# every relative import of the vendored modules resolves to a vendored file (a three.js update that adds one
# fails here, not in the browser)
node --input-type=module - "$OUT" <<'JS'
import { readFileSync, existsSync } from 'node:fs';
import path from 'node:path';
const out = process.argv[2];
const files = ['three/build/three.module.js', 'three/examples/jsm/controls/OrbitControls.js',
  'three/examples/jsm/loaders/ColladaLoader.js', 'three/examples/jsm/loaders/STLLoader.js', 'urdf-loader/src/URDFLoader.js'];
const seen = new Set();
const bad = [];
while (files.length) {
  const f = files.pop();
  if (seen.has(f)) continue;
  seen.add(f);
  const src = readFileSync(path.join(out, f), 'utf8');
  for (const m of src.matchAll(/(?:^|\n)\s*(?:import|export)\b[^'"]*?from\s*['"]([^'"]+)['"]/g)) {
    const spec = m[1];
    if (!spec.startsWith('.')) {
      if (spec !== 'three' && !spec.startsWith('three/examples/jsm/')) bad.push(`${f}: bare import ${spec} not in the import map`);
      else if (spec.startsWith('three/examples/jsm/')) files.push(`three/examples/jsm/${spec.slice(19)}`);
      continue;
    }
    const target = path.posix.normalize(path.posix.join(path.posix.dirname(f), spec));
    if (!existsSync(path.join(out, target))) bad.push(`${f}: ${spec} not vendored`);
    else files.push(target);
  }
}
if (bad.length) {
  console.error(`vendor-page.sh: ${bad.join('\n')}`);
  process.exit(1);
}
JS

printf '/three/\n/urdf-loader/\n/uplot/\n' > "$OUT/.gitignore"
echo "www/vendor/three and www/vendor/urdf-loader ready ($(du -sh "$OUT/three" | cut -f1), $(du -sh "$OUT/urdf-loader" | cut -f1))"
