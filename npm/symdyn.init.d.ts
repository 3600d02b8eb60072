// Loading the module (appended to the generated symdyn.d.ts by scripts/build-wasm.sh, replacing wasm-bindgen's
// declarations of the same names: the package's init and initSync also work without an argument in Node).

// The web types where the environment's lib declares them (lib "dom" or "webworker", @types/node), structural
// stand-ins where it does not: these declarations compile with any lib, under skipLibCheck false too.
type GlobalInstance<K extends string> = typeof globalThis extends { [P in K]: { prototype: infer T } } ? T : never;
type WasmNamespace = typeof globalThis extends { WebAssembly: infer W } ? W : never;
type WasmInstance<K extends string, Fallback> = [WasmNamespace] extends [never]
    ? Fallback
    : WasmNamespace extends { [P in K]: { prototype: infer T } } ? T : Fallback;

/** A compiled module (`WebAssembly.Module`). */
export type WasmModule = WasmInstance<"Module", object>;

/** The instance's memory (`WebAssembly.Memory`). */
export type WasmMemory = WasmInstance<"Memory", { readonly buffer: ArrayBuffer; grow(delta: number): number }>;

/** What `init` loads from: the URL of symdyn_bg.wasm (a string, URL or Request), a Response, its bytes or a compiled module. */
export type InitInput = string | GlobalInstance<"URL"> | GlobalInstance<"Request"> | GlobalInstance<"Response"> | ArrayBuffer | ArrayBufferView | WasmModule;

/** What `initSync` loads from: the bytes of symdyn_bg.wasm or a compiled module. */
export type SyncInitInput = ArrayBuffer | ArrayBufferView | WasmModule;

/** The loaded instance's exports; `memory` is its WebAssembly.Memory (the rest is internal to the package). */
export interface InitOutput {
    readonly memory: WasmMemory;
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

// `Model[Symbol.dispose]` with a lib that has no `Symbol.dispose` (before esnext.disposable); the same
// declaration as the lib's and @types/node's, so they merge.
declare global {
    interface SymbolConstructor {
        readonly dispose: unique symbol;
    }
}
