// The page's side of the module workers (worker.js): SymdynWorker wraps one worker (requests, replies, progress,
// the events pushed after a reply); the model worker, the spare and the wasm module compiled once for all.
//
// Workers: the model worker holds the Model shown on the page and answers develop / LaTeX requests; a load runs
// in a separate job worker which becomes the model worker when it succeeds. Cancel terminates the job worker
// only, so the shown model stays usable. A spare worker is kept warm.

import { boot, measure, syncBootMarks } from './timings.js';
import { page } from './state.js';

const workers = page.workers;

const WORKER_URL = new URL('./worker.js', import.meta.url);
const WASM_URL = new URL('./pkg/symdyn_bg.wasm', import.meta.url);

// The compiled module shared by all workers (null: each worker fetches and compiles it itself).
const wasmModule = boot?.module ?? compileWasm();

function compileWasm() {
  const slow = () => fetch(WASM_URL).then((r) => r.arrayBuffer()).then((b) => WebAssembly.compile(b));
  const p = WebAssembly.compileStreaming ? WebAssembly.compileStreaming(fetch(WASM_URL)).catch(slow) : slow();
  return p.catch(() => null);
}

export class Cancelled extends Error {
  constructor() {
    super('cancelled');
    this.name = 'Cancelled';
  }
}

export function deferred() {
  const p = {};
  p.promise = new Promise((resolve, reject) => Object.assign(p, { resolve, reject }));
  p.promise.catch(() => {});
  return p;
}

export class SymdynWorker {
  /** @param {object} [b] the boot object of index.html: adopt its worker, its buffered replies and requests -1, -2 */
  constructor(b) {
    this.id = ++workers.count;
    this.pending = new Map();
    this.events = new Map(); // req -> deferred of the event pushed after that request's reply (exports)
    this.dead = false;
    this.retiring = false;
    const workerError = (ev) => {
      ev?.preventDefault?.();
      this.fail(new Error(ev?.message ? `worker error: ${ev.message}` : 'the worker failed to start (is pkg/ built?)'));
    };
    if (b) {
      this.worker = b.worker;
      this.gate = b.gate;
      this.early = new Map([-1, -2].map((req) => [req, this.expect(req)]));
    } else {
      this.worker = new Worker(WORKER_URL, { type: 'module' });
      this.gate = wasmModule.then((module) => this.worker.postMessage({ req: 0, op: 'init', module: module ?? undefined }));
    }
    this.worker.onmessage = (ev) => this.receive(ev.data);
    this.worker.onerror = workerError;
    if (b) {
      for (const m of b.msgs.splice(0)) this.receive(m);
      if (b.error) workerError(b.error instanceof Error ? { message: b.error.message } : b.error);
    }
  }
  receive(m) {
    syncBootMarks();
    if (m.marks) for (const k of m.marks) measure(`worker ${this.id}: ${k.name}`, k.start - performance.timeOrigin, k.end - performance.timeOrigin);
    if (m.event) {
      const d = this.event(m.req);
      if (m.error) {
        if (m.fatal) this.dead = true;
        d.reject(new Error(m.error));
      } else d.resolve(m);
      return;
    }
    const p = this.pending.get(m.req);
    if (!p) return;
    if (m.progress) {
      p.lastProgress = m.progress;
      p.onProgress?.(m.progress);
      return;
    }
    this.pending.delete(m.req);
    if (m.result?.robotName != null) measure(`worker ${this.id}: load reply received`, performance.now());
    if (m.ok) p.resolve(m.result);
    else {
      if (m.fatal) this.dead = true;
      p.reject(new Error(m.message));
    }
    if (this.retiring && !this.pending.size) this.terminate();
  }
  expect(req) {
    const p = deferred();
    this.pending.set(req, p);
    return p;
  }
  /** The event pushed after the reply to request `req` (already arrived or still to come). */
  event(req) {
    let d = this.events.get(req);
    if (!d) this.events.set(req, (d = deferred()));
    if (this.dead) d.reject(new Cancelled());
    return d;
  }
  /** The reply to a request sent by the boot script (still pending or already arrived). */
  adopt(req, onProgress) {
    const p = this.early?.get(req);
    if (!p) return Promise.reject(new Error(`no early request ${req}`));
    p.onProgress = onProgress;
    if (p.lastProgress) onProgress?.(p.lastProgress);
    return p.promise;
  }
  /** A request; the promise has the request number as `.req`. */
  call(op, args = {}, onProgress) {
    if (this.dead) return Promise.reject(new Error('the worker stopped; reload the robot'));
    const req = workers.nextReq++;
    const p = this.expect(req);
    p.onProgress = onProgress;
    this.gate.then(() => this.worker.postMessage({ req, op, ...args }));
    const out = p.promise;
    out.req = req;
    return out;
  }
  fail(err) {
    this.dead = true;
    for (const p of this.pending.values()) p.reject(err);
    this.pending.clear();
    for (const d of this.events.values()) d.reject(err);
  }
  terminate() {
    this.worker.terminate();
    this.fail(new Cancelled());
  }
  /** Terminate once the requests already sent have been answered. */
  retire() {
    if (!this.pending.size) this.terminate();
    else this.retiring = true;
  }
}

/** A worker for a new job: the warm spare, else a new one. */
export function takeWorker() {
  if (workers.spare && !workers.spare.dead) {
    const w = workers.spare;
    workers.spare = null;
    return w;
  }
  return new SymdynWorker();
}

/** Keep a spare worker started (its wasm instantiated), so the next load does not wait for one. */
export function warmSpare() {
  if (!workers.spare || workers.spare.dead) {
    workers.spare = new SymdynWorker();
    workers.spare.call('hello').catch(() => {});
  }
}

/** Requests to a replaced model worker (a cancelled development restarts it) are asked again this often. */
const MODEL_RETRIES = 3;

/**
 * A request to the model worker that is asked again of the new one when the model worker is replaced while it
 * runs, as long as the robot `seq` (the shown one by default) is still shown: another robot's worker would
 * answer for the wrong model, so then it ends as `Cancelled`. Only for requests nobody cancels on purpose: a
 * cancelled development must stay cancelled, so `workers.model.call` does not do this itself.
 */
export async function callModel(op, args, seq = page.load.shown?.seq) {
  for (let attempt = 0; ; attempt++) {
    if (page.load.shown?.seq !== seq) throw new Cancelled();
    const w = workers.model;
    try {
      return await w.call(op, args);
    } catch (e) {
      if (!(e instanceof Cancelled && workers.model !== w)) throw e;
      if (attempt >= MODEL_RETRIES) throw new Error(`the model worker was restarted ${attempt + 1} times during "${op}"; try again`);
    }
  }
}
