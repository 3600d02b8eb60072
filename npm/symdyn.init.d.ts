// Loading the module (appended to the generated symdyn.d.ts by scripts/build-wasm.sh, replacing wasm-bindgen's
// declarations of the same names: the package's init and initSync also work without an argument in Node).

/** What `init` loads from: the URL of symdyn_bg.wasm, a Response, its bytes or a compiled WebAssembly.Module. */
export type InitInput = RequestInfo | URL | Response | BufferSource | WebAssembly.Module;

/** What `initSync` loads from: the bytes of symdyn_bg.wasm or a compiled WebAssembly.Module. */
export type SyncInitInput = BufferSource | WebAssembly.Module;

/** The loaded instance's exports; `memory` is its WebAssembly.Memory (the rest is internal to the package). */
export interface InitOutput {
    readonly memory: WebAssembly.Memory;
    readonly [name: string]: unknown;
}

/**
 * Load the module synchronously. In Node, `import ... from 'symdyn'` has already done it and this returns the
 * loaded instance; with no argument in Node it reads symdyn_bg.wasm next to the package's entry.
 *
 * @throws {TypeError} when there is no argument outside Node.
 * @throws {WebAssembly.CompileError} when the bytes are not the module.
 * @param input - `{ module }`: the bytes of symdyn_bg.wasm or a compiled WebAssembly.Module
 */
export function initSync(input?: { module: SyncInitInput } | SyncInitInput): InitOutput;

/**
 * Load the module (browsers and bundlers: once, before any other call). With no argument it fetches
 * symdyn_bg.wasm next to the package's entry (in Node it reads the file); a bundler that renames the file
 * passes its URL as `{ module_or_path: url }`. Later calls return the loaded instance.
 *
 * @throws {Error} when the file cannot be fetched or is not the module.
 * @param input - `{ module_or_path }`: a URL, a Response, the bytes or a compiled WebAssembly.Module
 */
export default function init(
    input?: { module_or_path: InitInput | Promise<InitInput> } | InitInput | Promise<InitInput>,
): Promise<InitOutput>;
