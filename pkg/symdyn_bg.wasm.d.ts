// `import wasmUrl from 'symdyn/symdyn_bg.wasm'` in a bundled app: a bundler's file loader (esbuild
// `--loader:.wasm=file`) emits symdyn_bg.wasm and gives its URL, relative to the bundle unless a public path is
// set; pass it on as `await init({ module_or_path: new URL(wasmUrl, import.meta.url) })`.
declare const wasmUrl: string;
export default wasmUrl;
