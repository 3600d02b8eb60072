// Closed chains on the page: the passive joints follow the driven ones through the wasm model's closed-chain
// completion (Model.eval of a model with loops runs Newton on the loop closure from the q it is given, then the
// velocity and acceleration constraints). Newton converges from a nearby guess only, so a move of the driven
// joints is followed in small steps from the last completed pose (continuation), and the first pose is searched
// from deterministic seeds. Used by the page (small robots) and by the eval worker alike; all synchronous, and
// no call throws: a loop that cannot close is a reported outcome.

const STEP_FRACTION = 1 / 48; // largest continuation step of a driven joint, as a fraction of its slider range
const PASSIVE_SEEDS = 64; // first-pose seeds varying the passive joints only (driven joints where the sliders are)
const ALL_SEEDS = 400; // then seeds varying every joint (some mechanisms do not close with the driven joints at 0)
const PRIMES = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71];

/**
 * The driven and passive joints of a closed chain as DOF indices, with each joint's range (the sliders' limits).
 * @param {string[]} dofNames  the model's DOF order
 * @param {{active: string[], passive: string[]}} closure  Model.closure()
 * @param {{lower: number, upper: number}[]} limits  per DOF
 */
export function closedSpec(dofNames, closure, limits) {
  const index = (names) => names.map((n) => dofNames.indexOf(n)).filter((i) => i >= 0);
  return {
    active: index(closure.active),
    passive: index(closure.passive),
    ranges: limits.map((l) => ({ lower: l.lower, upper: l.upper })),
  };
}

/** The k-th point of the Halton sequence in `base` (in [0, 1)): seeds spread evenly and the same every run. */
function halton(k, base) {
  let f = 1;
  let r = 0;
  for (let i = k; i > 0; i = Math.floor(i / base)) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}

function tryEval(model, q, dq, ddq) {
  try {
    return { r: model.eval(q, dq, ddq) };
  } catch (e) {
    return { error: e?.message ?? String(e) };
  }
}

/**
 * A first closed pose: q0 as given, then seeds for the passive joints, then seeds for every joint (each within
 * its range). Returns {r, guess} (guess: the q given to Model.eval, which completes it to r.q) or {error}.
 */
export function assemble(model, spec, q0, dq, ddq) {
  let out = tryEval(model, q0, dq, ddq);
  if (out.r) return { r: out.r, guess: Float64Array.from(q0) };
  const first = out.error;
  const seeded = (k, joints) => {
    const q = Float64Array.from(q0);
    joints.forEach((i, j) => {
      const { lower, upper } = spec.ranges[i];
      q[i] = lower + (upper - lower) * halton(k, PRIMES[j % PRIMES.length]);
    });
    return q;
  };
  const all = spec.ranges.map((_, i) => i);
  for (const [joints, count] of [[spec.passive, PASSIVE_SEEDS], [all, ALL_SEEDS]]) {
    for (let k = 1; k <= count; k++) {
      const q = seeded(k, joints);
      out = tryEval(model, q, dq, ddq);
      if (out.r) return { r: out.r, guess: q };
    }
  }
  return { error: `no closed pose found from ${1 + PASSIVE_SEEDS + ALL_SEEDS} starting guesses (${first})` };
}

/**
 * Follow the driven joints from a completed pose `good` to the driven values of `target`, in steps of at most
 * STEP_FRACTION of each driven joint's range. Returns {r, guess} of the last pose that closed (the target when
 * every step closed) and, when a step failed, `error` (the completion's message) and `at` (the q it failed at);
 * r is null when even the first step failed.
 */
export function follow(model, spec, good, target, dq, ddq) {
  let steps = 1;
  for (const i of spec.active) {
    const { lower, upper } = spec.ranges[i];
    const step = Math.max(1e-6, (upper - lower) * STEP_FRACTION);
    steps = Math.max(steps, Math.ceil(Math.abs(target[i] - good[i]) / step));
  }
  let last = { r: null, guess: null };
  let from = Float64Array.from(good);
  for (let k = 1; k <= steps; k++) {
    const q = Float64Array.from(from);
    for (const i of spec.active) q[i] = k === steps ? target[i] : good[i] + ((target[i] - good[i]) * k) / steps;
    const out = tryEval(model, q, dq, ddq);
    if (!out.r) return { ...last, error: out.error, at: q };
    last = { r: out.r, guess: q };
    from = Float64Array.from(out.r.q);
  }
  return last;
}

/** One live update of a closed chain: assemble when there is no completed pose yet, else follow from it. */
export function closedStep(model, spec, good, target, dq, ddq) {
  return good ? follow(model, spec, good, target, dq, ddq) : assemble(model, spec, target, dq, ddq);
}
