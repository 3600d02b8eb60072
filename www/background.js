// The idle-time queue: work that can wait (the rest of long sums, graph-equation entries, the rest of a long
// expression list), one task per idle period so the page stays responsive. Paused while a load waits for its
// visible expressions, so they are painted first.

import { page } from './state.js';

const bg = page.background;

export function whenIdle(fn) {
  if (window.requestIdleCallback) requestIdleCallback(fn, { timeout: 300 });
  else setTimeout(fn, 30);
}

/** A task for an idle period: run() unless its target has left the document by then. */
export function queueBackground(target, run) {
  bg.queue.push({ target, run });
}

/** Forget the queued tasks (they belong to the previous model). */
export function clearBackground() {
  bg.queue.length = 0;
}

export function runBackground() {
  if (bg.running || bg.paused) return;
  bg.running = true;
  const step = () => {
    if (bg.paused) {
      bg.running = false;
      return;
    }
    const task = bg.queue.shift();
    if (!task) {
      bg.running = false;
      bg.waiters.splice(0).forEach((r) => r());
      return;
    }
    if (!task.target || task.target.isConnected) task.run();
    whenIdle(step);
  };
  whenIdle(step);
}

export function pauseBackground(paused) {
  bg.paused = paused;
  if (!paused) runBackground();
}

/** Resolves when the queue is empty. */
export function backgroundDone() {
  return new Promise((r) => {
    bg.waiters.push(r);
    if (!bg.running && !bg.queue.length) r();
    else runBackground();
  });
}
