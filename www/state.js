// The page's mutable state, in one object. Every module that keeps something between events keeps it here, in
// its own part (one part per role), so what the page remembers is listed in one place. Values that never
// change after start-up (constants, the boot object) stay in their modules.

export const page = {
  /** The workers (workers.js). */
  workers: {
    model: null, // SymdynWorker holding the displayed model (develop, LaTeX, export, trace requests)
    spare: null, // a warm worker with no model, taken by the next load
    nextReq: 1, // request numbers, unique over all workers
    count: 0, // workers made so far (their ids, in the timing marks)
  },
  /** Loading and the shown robot (loading.js). */
  load: {
    shown: null, // { seq, info, source, options, label, t0, rec }: the model on the page
    job: null, // { worker, seq, cancelled }: a load in progress
    reducer: null, // { worker, seq, cancelled, t0 }: the background reduction of a small robot
    seq: 0, // loads started so far
    finished: 0, // loads finished (success, error or cancel): body[data-finished]
    exports: null, // { seq, files: {target: Blob | {error}} | null, promise }: the export texts of the shown model
    bundledUrdf: new Map(), // bundled robot id -> URDF text (the 3D view and the live numbers)
  },
  /** The expression list (expressions.js). */
  list: {
    observer: null, // IntersectionObserver rendering open entries as they scroll into view
    inflight: new Set(), // promises of entries being rendered
    entries: new Map(), // expression name -> its <details> in the shown list
  },
  /** The idle-time queue (background.js): rest of long sums, graph entries. */
  background: {
    queue: [], // [{ target, run }]
    running: false,
    paused: false, // while a load waits for its visible expressions
    waiters: [], // resolvers of backgroundDone()
  },
  /** The student's place (place.js) and the open expression (featured.js). */
  place: {
    openExpr: 'H11', // the open expression: in the URL hash, the featured box and the trace
    pendingExpr: null, // the open expression a link asks for, taken by the next load of a new robot
    hashExtras: null, // (URLSearchParams) => void: the shared lesson's parts of the hash (share.js)
    minHeightTimer: 0, // releases the list's kept height after a mode switch or a new robot
  },
  /** Settings the student chose (settings.js). */
  settings: {
    digits: 6, // significant digits of displayed coefficients; 0 = full precision
  },
  /** Timing marks (timings.js): window.symdynTimings itself, and how many boot marks were copied into it. */
  timings: {
    bootMarksCopied: 0,
  },
  /** The phase-3 trace of the open expression (trace.js). */
  trace: {
    deps: null, // { call, current, katexReady, katexOptions, isCancelled }
    shown: null, // { name, total, items (the li listed so far), more(n), pos, timer }
  },
  /** The classroom: sliders, live numbers, 3D view (classroom.js, sliders.js, live.js). */
  classroom: {
    ctx: null, // { makeWorker, measure, timings }
    robot: null, // the robot shown: { key, dofNames, limits, q, dq, ddq, closed, good, ... } (classroom.js)
    evalWorker: null, // a worker of its own for the live numbers (big robots, or until `local` is ready)
    evalLoad: null, // promise of the eval worker's load of the current robot
    evalBusy: false, // an eval is in flight in the eval worker
    evalDirty: false, // the state changed while it was: evaluate once more when it answers
    local: null, // { robot, model }: the same wasm model in the page (small robots), evaluated synchronously
    wasmPage: null, // promise of the page's own wasm instance
    inputT: null, // performance.now() of the oldest input not yet shown
    view: null, // RobotView (view3d.js)
    viewModule: null, // promise of view3d.js
    scale: { tau: 1e-9, hg: 1e-9 }, // the bars' common scale (only grows while the robot is shown)
  },
};
