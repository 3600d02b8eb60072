/* @ts-self-types="./symdyn.d.ts" */
// symdyn: the symbolic dynamic model of a robot from its URDF, in WebAssembly.
//
// The package's entry for browsers, bundlers and Deno (Node resolves `symdyn` to symdyn.node.js, which loads
// the module on import). A thin layer over the wasm-bindgen glue (symdyn_glue.js, built by
// scripts/build-wasm.sh from src/wasm.rs), which checks every argument but a Model inside the module. This
// file adds what only JavaScript can see:
//   - a Model argument or `this` that is not a live Model ("model was freed"), a second free() (nothing);
//   - a call before the module is loaded, and init()/initSync() without arguments in Node (read from disk);
//   - an instance that trapped (WebAssembly.RuntimeError, stack overflow): every later call says so instead
//     of working on memory the trap left half-updated;
//   - a Model used from inside its own develop() progress callback, or develop() on a model that another call
//     is using (a clear Error instead of wasm-bindgen's aliasing message).
import glueInit, * as glue from './symdyn_glue.js';

const { Model } = glue;

/** The instance's exports once loaded (what init/initSync return). */
let instance = null;
/** The error that trapped the instance; it is unusable from then on. */
let trapped = null;
/** Models in use by a call that has not returned (a progress callback runs inside it): model -> function. */
const inUse = new Map();
/** The models a develop() call is changing. */
const changing = new Set();

function describe(v) {
  try {
    if (v === null) return 'null';
    switch (typeof v) {
      case 'undefined':
        return 'undefined';
      case 'string':
        return v.length <= 40 ? `the string ${JSON.stringify(v)}` : `a string of ${v.length} characters`;
      case 'number':
      case 'boolean':
        return `the ${typeof v} ${v}`;
      case 'function':
        return 'a function';
      case 'object': {
        if (Array.isArray(v)) return `an array of ${v.length} items`;
        const name = Object.getPrototypeOf(v)?.constructor?.name;
        return !name || name === 'Object' ? 'an object' : `${/^[AEIOU]/.test(name) ? 'an' : 'a'} ${name}`;
      }
      default:
        return `a ${typeof v}`;
    }
  } catch {
    return 'an object that cannot be inspected';
  }
}

// The Models the module made (not a Proxy of one, nor an object with Model.prototype): only these reach it.
const genuine = new WeakSet();
const wrap = Model.__wrap;
Model.__wrap = function (ptr) {
  const m = wrap.call(this, ptr);
  genuine.add(m);
  return m;
};

function isModel(v) {
  return genuine.has(v);
}

function checkLoaded(fn) {
  if (trapped) {
    throw new WebAssembly.RuntimeError(
      `${fn}: the WebAssembly instance trapped in an earlier call (${trapped.message}) and cannot be used any more: ` +
        'reload the page or restart the process (and please report the input that caused it)',
    );
  }
  if (!instance) {
    throw new Error(
      `${fn}: the WebAssembly module is not loaded: call \`await init()\` (or initSync) first; ` +
        "in Node, `import ... from 'symdyn'` loads it for you",
    );
  }
}

function checkModel(fn, param, m) {
  if (!isModel(m)) {
    throw new TypeError(`${fn}: ${param} must be a Model (from generate or reduce), got ${describe(m)}`);
  }
  if (!m.__wbg_ptr) {
    throw new Error(`${fn}: model was freed (free() was called on it); generate or reduce a new one`);
  }
  if (changing.has(m)) {
    throw new Error(`${fn}: the model is being changed by its develop() call (this was called from its onProgress); call it after develop returns`);
  }
}

/** Exceptions thrown by progress callbacks during the current call (propagated unchanged, not traps). */
const callbackErrors = new Set();
let depth = 0;

/** A progress callback whose exceptions are remembered as the caller's (anything else is left to the module to check). */
function tracked(onProgress) {
  if (typeof onProgress !== 'function') return onProgress;
  return (p) => {
    try {
      return onProgress(p);
    } catch (e) {
      callbackErrors.add(e);
      throw e;
    }
  };
}

/** Run a call into the module: marks the models it uses, and the instance as trapped when it traps. */
function run(models, fn, f) {
  for (const m of models) inUse.set(m, (inUse.get(m) ?? 0) + 1);
  depth++;
  try {
    return f();
  } catch (e) {
    const trap = e instanceof WebAssembly.RuntimeError || (e instanceof RangeError && /call stack/i.test(e.message));
    if (trap && !callbackErrors.has(e)) trapped ??= e;
    throw e;
  } finally {
    if (--depth === 0) callbackErrors.clear();
    for (const m of models) {
      const n = inUse.get(m) - 1;
      if (n) inUse.set(m, n);
      else inUse.delete(m);
    }
  }
}

// Every method and getter of Model: a live model first; free() twice is a no-op.
for (const [key, d] of Object.entries(Object.getOwnPropertyDescriptors(Model.prototype))) {
  if (key === 'constructor' || key === 'free' || key.startsWith('__')) continue;
  const fn = `Model.${key}`;
  if (typeof d.value === 'function') {
    const method = d.value;
    const mutating = key === 'develop';
    d.value = {
      [key](...args) {
        checkLoaded(fn);
        checkModel(fn, 'this', this);
        if (mutating && inUse.has(this)) {
          throw new Error(`${fn}: the model is in use by a call that has not returned (develop was called from its onProgress); call it afterwards`);
        }
        if (!mutating) return run([this], fn, () => method.apply(this, args));
        args[1] = tracked(args[1]);
        changing.add(this);
        try {
          return run([this], fn, () => method.apply(this, args));
        } finally {
          changing.delete(this);
        }
      },
    }[key];
  } else if (d.get) {
    const get = d.get;
    d.get = {
      [key]() {
        checkLoaded(fn);
        checkModel(fn, 'this', this);
        return run([this], fn, () => get.call(this));
      },
    }[key];
  }
  Object.defineProperty(Model.prototype, key, d);
}

/** Release the model's WebAssembly memory (also when a call still uses it: then when that call returns). */
function free() {
  if (!isModel(this) || !this.__wbg_ptr) return;
  const ptr = this.__destroy_into_raw();
  // allow_delayed = 1: when a call in progress holds the model (free from a progress callback), Rust drops it
  // when that call returns instead of throwing.
  if (instance && !trapped) instance.__wbg_model_free(ptr, 1);
}
Object.defineProperty(Model.prototype, 'free', { value: free, writable: true, configurable: true });
if (Symbol.dispose) Object.defineProperty(Model.prototype, Symbol.dispose, { value: free, writable: true, configurable: true });

export { Model };

export function generate(urdfText, options, onProgress) {
  checkLoaded('generate');
  return run([], 'generate', () => glue.generate(urdfText, options, tracked(onProgress)));
}

export function reduce(model, options, onProgress) {
  checkLoaded('reduce');
  checkModel('reduce', 'model', model);
  return run([model], 'reduce', () => glue.reduce(model, options, tracked(onProgress)));
}

export function exportModel(model, target, options) {
  checkLoaded('exportModel');
  checkModel('exportModel', 'model', model);
  return run([model], 'exportModel', () => glue.exportModel(model, target, options));
}

export function identify(model, data, options) {
  checkLoaded('identify');
  checkModel('identify', 'model', model);
  return run([model], 'identify', () => glue.identify(model, data, options));
}

export function bundledRobots() {
  checkLoaded('bundledRobots');
  return run([], 'bundledRobots', () => glue.bundledRobots());
}

export function version() {
  checkLoaded('version');
  return run([], 'version', () => glue.version());
}

/** Node's fs when running in Node (without importing it, so bundlers see no `node:` import). */
function nodeFs() {
  const p = globalThis.process;
  return p?.versions?.node && typeof p.getBuiltinModule === 'function' ? p.getBuiltinModule('node:fs') : null;
}

const WASM_FILE = 'symdyn_bg.wasm';

/**
 * Load the module synchronously from the bytes of symdyn_bg.wasm or a compiled WebAssembly.Module; with no
 * argument in Node, from the file next to this one. Later calls return the loaded instance.
 */
export function initSync(input) {
  if (instance) return instance;
  if (input === undefined) {
    const fs = nodeFs();
    if (!fs) {
      throw new TypeError(`initSync: pass { module } with the bytes of ${WASM_FILE} or a WebAssembly.Module (or use \`await init()\`)`);
    }
    input = { module: fs.readFileSync(new URL(WASM_FILE, import.meta.url)) };
  }
  instance = glue.initSync(input);
  return instance;
}

/**
 * Load the module: with no argument from symdyn_bg.wasm next to this file (fetched; in Node read from disk), or
 * from `{ module_or_path }` (a URL, a Response, bytes or a WebAssembly.Module). Later calls return the loaded
 * instance.
 */
export default async function init(input) {
  if (instance) return instance;
  if (input === undefined && nodeFs() && new URL(WASM_FILE, import.meta.url).protocol === 'file:') {
    return initSync();
  }
  const out = await glueInit(input);
  instance ??= out;
  return instance;
}
