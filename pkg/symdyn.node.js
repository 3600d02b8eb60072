/* @ts-self-types="./symdyn.d.ts" */
// symdyn for Node: the same API as symdyn.js, with the WebAssembly module loaded synchronously on import from
// symdyn_bg.wasm next to this file, so `import { generate } from 'symdyn'` is all a Node program needs.
// (`await init()` and `initSync()` still work: they return the loaded instance.)
import { readFileSync } from 'node:fs';
import { initSync } from './symdyn.js';

initSync({ module: readFileSync(new URL('./symdyn_bg.wasm', import.meta.url)) });

export * from './symdyn.js';
export { default } from './symdyn.js';
