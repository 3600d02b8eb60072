// A link per exercise: the URL hash restores the robot (bundled: robot=ID; uploaded: upload=KEY, the URDF kept in
// this browser's localStorage under that key, and in the link itself (urdf=, deflate + base64url) when it is
// small enough), the mode, the open expression (place.js writes those), the joint positions (q=), the motion
// preset (motion=; the custom one with dq= and ddq=) and the trajectory (traj=KIND,DURATION; ts=, te= its poses).
// "Copy a link to this lesson" (#share-link) writes the hash and copies the address (#share-out shows it,
// data-url holds it).

import { classroomRobot, setPose } from './classroom.js';
import { writeHash } from './place.js';
import { applyTrajectorySettings, trajectorySettings } from './trajectory.js';
import { page } from './state.js';
import { $ } from './dom.js';

const LINK_URDF_MAX = 6000; // characters of compressed URDF carried in a link
const STORED_MAX = 8; // uploaded URDFs kept in localStorage
const PREFIX = 'symdyn.urdf.';

/** A key of a URDF text: its FNV-1a hash and length. */
export function urdfKey(text) {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) h = Math.imul(h ^ text.charCodeAt(i), 16777619) >>> 0;
  return `${h.toString(16).padStart(8, '0')}-${text.length}`;
}

function store(key, name, text) {
  try {
    const index = JSON.parse(localStorage.getItem(`${PREFIX}index`) ?? '[]').filter((k) => k !== key);
    index.push(key);
    while (index.length > STORED_MAX) localStorage.removeItem(PREFIX + index.shift());
    localStorage.setItem(PREFIX + key, JSON.stringify({ name, text }));
    localStorage.setItem(`${PREFIX}index`, JSON.stringify(index));
  } catch {
    // storage full or off: the link carries the URDF when small, else it names a robot this browser lacks
  }
}

function stored(key) {
  try {
    const v = JSON.parse(localStorage.getItem(PREFIX + key) ?? 'null');
    return v && typeof v.text === 'string' ? v : null;
  } catch {
    return null;
  }
}

const b64url = (bytes) => btoa(String.fromCharCode(...bytes)).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
const unb64url = (s) => Uint8Array.from(atob(s.replace(/-/g, '+').replace(/_/g, '/')), (c) => c.charCodeAt(0));

async function deflate(text) {
  const stream = new Blob([text]).stream().pipeThrough(new CompressionStream('deflate-raw'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

/** The text `bytes` inflate to, read no further than `maxChars` UTF-16 units (a link could otherwise carry a
 * few kB that inflate to gigabytes): null when it is longer. */
async function inflate(bytes, maxChars) {
  const reader = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate-raw'))
    .pipeThrough(new TextDecoderStream()).getReader();
  let text = '';
  for (;;) {
    const { done, value } = await reader.read();
    if (done) return text;
    text += value;
    if (text.length > maxChars) {
      await reader.cancel();
      return null;
    }
  }
}

const S = { linkUrdf: new Map() }; // key -> compressed text for the link (computed once per upload)

const list = (xs) => Array.from(xs, (x) => Number(x.toPrecision(12))).join(',');
const parseList = (s, n) => {
  if (!s) return null;
  const v = s.split(',').map(Number);
  return v.length === n && v.every(Number.isFinite) ? v : null;
};

/** The lesson's parts of the hash (added by place.writeHash after robot, mode, expr). */
function extras(h) {
  const shown = page.load.shown;
  if (!shown) return;
  if (shown.source.kind === 'text') {
    const key = urdfKey(shown.source.text);
    h.set('upload', key);
    h.set('name', shown.source.fileName ?? 'shared.urdf');
    const z = S.linkUrdf.get(key);
    if (z && z.length <= LINK_URDF_MAX) h.set('urdf', z);
  }
  const robot = classroomRobot();
  if (!robot) return;
  h.set('q', list(robot.q));
  const preset = $('motion-preset').value;
  if (preset && preset !== 'rest') h.set('motion', preset);
  if (preset === 'custom') {
    h.set('dq', list(robot.dq));
    h.set('ddq', list(robot.ddq));
  }
  const tr = trajectorySettings();
  h.set('traj', `${tr.kind},${tr.duration}`);
  if (tr.start) h.set('ts', list(tr.start));
  if (tr.end) h.set('te', list(tr.end));
}

/** The uploaded robot a link names: {source} from the link's URDF or this browser's storage, {error}, or null. */
export async function sharedRobot() {
  const h = new URLSearchParams(location.hash.slice(1));
  const key = h.get('upload');
  if (!key || !/^[0-9a-f]{8}-\d{1,9}$/.test(key)) return null;
  let text = null;
  let name = h.get('name') || 'shared.urdf';
  const z = h.get('urdf');
  if (z) {
    // a link carries at most LINK_URDF_MAX characters of it, which inflate to the key's length
    const length = Number(key.split('-')[1]);
    if (z.length > LINK_URDF_MAX) return { error: `The link's URDF is longer than a link carries (${LINK_URDF_MAX} characters): the link is damaged.` };
    try {
      text = await inflate(unb64url(z), length);
    } catch (e) {
      return { error: `The link's URDF could not be read: ${e.message}` };
    }
    if (text == null) return { error: "The link's URDF is longer than its key says: the link is damaged." };
  }
  if (text == null) {
    const s = stored(key);
    if (s) ({ text, name } = s);
  }
  if (text == null) return { error: 'This link names a robot uploaded in another browser: it is not stored here (open its URDF file).' };
  if (urdfKey(text) !== key) return { error: "The link's URDF does not match its key: the link is damaged." };
  return { source: { kind: 'text', text, fileName: name } };
}

/** After a load from a link: the joint positions, the motion and the trajectory it names. `rewrite`: the hash
 * written again from what is shown (not while a hash edited on the open page is still to be read by place.js). */
function restore(h, rewrite = true) {
  const robot = classroomRobot();
  if (!robot) return;
  const n = robot.dofNames.length;
  const motion = h.get('motion');
  const select = $('motion-preset');
  if (motion && [...select.options].some((o) => o.value === motion)) {
    select.value = motion;
    select.dispatchEvent(new Event('change'));
  }
  const dq = parseList(h.get('dq'), n);
  const ddq = parseList(h.get('ddq'), n);
  if (motion === 'custom' && dq && ddq) {
    for (const mi of document.querySelectorAll('#motion-sliders input[type=range]')) {
      const i = robot.dofNames.indexOf(mi.dataset.jointDq ?? mi.dataset.jointDdq);
      if (i >= 0) mi.value = String((mi.dataset.jointDq != null ? dq : ddq)[i]);
    }
  }
  const q = parseList(h.get('q'), n);
  if (q) setPose(q, motion === 'custom' ? dq : null, motion === 'custom' ? ddq : null);
  const tr = (h.get('traj') ?? '').split(',');
  if (tr[0]) applyTrajectorySettings({ kind: tr[0], duration: Number(tr[1]), start: parseList(h.get('ts'), n), end: parseList(h.get('te'), n) });
  if (rewrite) writeHash();
}

export function initShare() {
  page.place.hashExtras = extras;
  // restore what the link names once, after the first load of the robot it names
  let pending = new URLSearchParams(location.hash.slice(1));
  document.addEventListener('symdyn:robot', (ev) => {
    const src = ev.detail.source;
    if (src.kind === 'text') {
      const key = urdfKey(src.text);
      store(key, src.fileName, src.text);
      deflate(src.text).then((z) => S.linkUrdf.set(key, b64url(z)), () => {});
    }
    const h = pending;
    pending = null;
    // after showRobot has built the sliders (same task, later)
    if (h) setTimeout(() => restore(h), 0);
  });
  window.addEventListener('hashchange', () => {
    const h = new URLSearchParams(location.hash.slice(1));
    const shown = page.load.shown;
    const same = shown && ((shown.source.kind === 'bundled' && shown.source.id === h.get('robot')) || (shown.source.kind === 'text' && urdfKey(shown.source.text) === h.get('upload')));
    if (same) restore(h, false);
    else pending = h;
  });
  $('share-link').addEventListener('click', async () => {
    writeHash();
    const url = location.href;
    const out = $('share-out');
    out.dataset.url = url;
    out.textContent = url.length > 120 ? `${url.slice(0, 117)}…` : url;
    try {
      await navigator.clipboard.writeText(url);
      out.textContent = `copied: ${out.textContent}`;
    } catch {
      // no clipboard here (permissions): the link is shown
    }
  });
}
