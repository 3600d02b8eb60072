// Shared helpers for the Node tests of the built package (pkg/).
import { readFileSync, existsSync } from 'node:fs';
import { fileURLToPath, pathToFileURL } from 'node:url';
import path from 'node:path';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
// SYMDYN_PKG=/other/pkg tests another build of the package.
export const PKG = path.resolve(process.env.SYMDYN_PKG ?? path.join(ROOT, 'pkg'));

/**
 * Import pkg/ the way Node resolves `import ... from 'symdyn'` (the "node" condition of its exports map, which
 * loads the wasm on import). `instance` is the loaded instance's exports (`instance.memory` its memory).
 */
export async function loadPackage() {
  const pj = path.join(PKG, 'package.json');
  if (!existsSync(pj) || !existsSync(path.join(PKG, 'symdyn_bg.wasm'))) {
    throw new Error('pkg/ is not built: run scripts/build-wasm.sh first');
  }
  const meta = JSON.parse(readFileSync(pj, 'utf8'));
  const entry = meta.exports?.['.']?.node;
  if (!entry) throw new Error('pkg/package.json: exports["."].node missing');
  const mod = await import(pathToFileURL(path.join(PKG, entry)).href);
  const instance = mod.initSync(); // already loaded: returns the instance
  return { mod, meta, instance };
}

/** The instance's memory in MiB. */
export function memoryMiB(instance) {
  return instance.memory.buffer.byteLength / 2 ** 20;
}

/** The error `f` throws (fails the test when it returns). */
export function thrown(f) {
  try {
    f();
  } catch (e) {
    return e;
  }
  throw new Error(`expected ${f} to throw`);
}

/** Deterministic pseudo-random numbers in [lo, hi). */
export function rng(seed = 1) {
  let s = seed >>> 0 || 1;
  return (lo = -1, hi = 1) => {
    s ^= s << 13;
    s >>>= 0;
    s ^= s >>> 17;
    s ^= s << 5;
    s >>>= 0;
    return lo + ((hi - lo) * s) / 4294967296;
  };
}

export function randomVec(r, n, lo = -1, hi = 1) {
  return Float64Array.from({ length: n }, () => r(lo, hi));
}

/**
 * Norm-wise relative comparison: max_i |a_i - b_i| <= rel * max(max_i |b_i|, floor).
 * Returns null when close, else a description of the worst entry.
 */
export function compareVec(a, b, rel = 1e-9, floor = 1e-9) {
  a = Array.from(a);
  b = Array.from(b);
  if (a.length !== b.length) return `length ${a.length} != ${b.length}`;
  let scale = floor;
  for (const x of b) scale = Math.max(scale, Math.abs(x));
  let worst = -1;
  let worstErr = 0;
  for (let i = 0; i < a.length; i++) {
    const e = Math.abs(a[i] - b[i]);
    if (!(e <= worstErr)) {
      worstErr = e;
      worst = i;
    }
  }
  if (worst >= 0 && !(worstErr <= rel * scale)) {
    return `entry ${worst}: ${a[worst]} vs ${b[worst]} (|diff| ${worstErr.toExponential(3)} > ${rel} * ${scale.toExponential(3)})`;
  }
  return null;
}

export function flat(m) {
  return Array.isArray(m) && Array.isArray(m[0]) ? m.flat() : Array.from(m);
}

export const TARGETS = ['latex', 'c', 'c-header', 'rust', 'js', 'ts', 'python', 'numpy', 'matlab'];

export function readData(rel) {
  const p = path.join(ROOT, rel);
  return existsSync(p) ? readFileSync(p, 'utf8') : null;
}

/** SYMDYN_REQUIRE_TOOLS set (not to 0): CI, where nothing may be skipped. */
export const REQUIRE_TOOLS = !['', '0'].includes(process.env.SYMDYN_REQUIRE_TOOLS ?? '');

/**
 * A test's `skip` option: `reason` (a string) when it cannot run, false when it can. With SYMDYN_REQUIRE_TOOLS
 * set (CI) a reason throws instead, so the file fails rather than skip.
 */
export function skipUnless(reason) {
  if (!reason) return false;
  if (REQUIRE_TOOLS) throw new Error(`cannot run (SYMDYN_REQUIRE_TOOLS is set): ${reason}`);
  return reason;
}
