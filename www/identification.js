// Identification (#identification): the base parameters of the shown robot (Model.baseParameters(): by
// Gautier-Khalil's closed-form grouping rules, then the numerical rank of the regressor, each a combination of
// standard parameters with its URDF value and where its definition comes from)
// and a download of the regressor Y and the base regressor Y_b as code in a chosen language
// (exportModel(model, target, { outputs: ['Y', 'Yb'] }): functions `regressor` and `base_regressor`).
// Every text goes in with textContent (dom.js `el`), like everything else that derives from a URDF.

import { saveBlob, fileStem, TARGETS } from './downloads.js';
import { showError } from './status.js';
import { Cancelled, callModel } from './workers.js';
import { page } from './state.js';
import { $, el } from './dom.js';

const loads = page.load;

/** Robots up to this many DOF get their base parameters computed at once; larger ones on request. */
const AUTO_DOF = 12;

/** The languages the regressor downloads in (the code targets; the C source's include names its header). */
const CODE_TARGETS = TARGETS.filter((t) => t.target !== 'latex');

/** File name of the regressor download in target `t`. */
function regressorFile(t) {
  return fileStem() + t.suffix.replace('_dynamics', '_regressor');
}

/** The section for a newly shown model `info`: its base parameters (now, or on request) and the download. */
export function renderIdentification(info) {
  const box = $('identification');
  if (!box) return;
  const list = $('base-params');
  const count = $('base-count');
  list.replaceChildren();
  box.dataset.ready = 'false';
  const seq = loads.shown?.seq;
  const compute = $('base-compute');
  const run = () => {
    compute.hidden = true;
    count.textContent = 'Computing the base parameters…';
    showBaseParameters(seq);
  };
  compute.onclick = run;
  if (info.dofNames.length <= AUTO_DOF) run();
  else {
    count.textContent = `${info.dofNames.length} DOF: the rank of the regressor takes a moment.`;
    compute.hidden = false;
  }
  const select = $('regressor-lang');
  if (!select.options.length) {
    for (const t of CODE_TARGETS) select.append(el('option', { value: t.target, text: t.label }));
  }
  $('regressor-download').onclick = () => downloadRegressor(CODE_TARGETS.find((t) => t.target === select.value));
}

async function showBaseParameters(seq) {
  const box = $('identification');
  let b;
  try {
    b = await callModel('baseParameters', undefined, seq);
  } catch (e) {
    if (loads.shown?.seq !== seq) return; // another robot is shown now: its own request is under way
    $('base-count').textContent = `The base parameters could not be computed: ${e.message}`;
    box.dataset.ready = 'error';
    return;
  }
  if (loads.shown?.seq !== seq) return;
  $('base-count').textContent =
    `${b.rank} base parameters of ${b.standard.length} standard ones (${howFound(b)})` +
    (b.unidentifiable.length ? `; not identifiable: ${b.unidentifiable.join(' ')}` : '') + '.';
  const list = $('base-params');
  list.replaceChildren(
    ...b.base.map((p) =>
      // a parameter that is its own base parameter reads "MY1 = 0", not "MY1 = MY1 = 0"
      el('li', { dataset: { name: p.name, source: p.source ?? 'rank' } }, el('code', { text: p.text === `${p.name} = ${p.name}` ? p.name : p.text }),
        el('span', { class: 'base-value', text: ` = ${formatValue(p.value)}${p.source === 'rank' && b.grouping === 'rules' ? ' (completed by the rank)' : ''}` })),
    ),
  );
  box.dataset.ready = 'true';
}

function howFound(b) {
  const rank = 'numerical rank of the regressor over 200 random states';
  return b.grouping === 'rules' ? `Gautier–Khalil's grouping rules in closed form, then the ${rank}` : rank;
}

function formatValue(v) {
  return Number.isFinite(v) ? Number(v.toPrecision(6)).toString() : String(v);
}

async function downloadRegressor(t) {
  if (!loads.shown || !t) return;
  const button = $('regressor-download');
  button.disabled = true;
  try {
    let { text } = await callModel('export', { target: t.target, outputs: ['Y', 'Yb'] });
    if (t.target === 'c') {
      // the source includes the header under the name the header download gets
      const stem = fileStem();
      text = text.replace(`#include "${stem}_dynamics.h"`, `#include "${stem}_regressor.h"`);
    }
    saveBlob(new Blob([text], { type: `${t.mime};charset=utf-8` }), regressorFile(t));
  } catch (e) {
    if (!(e instanceof Cancelled)) showError(`Export of the regressor to ${t.label} failed: ${e.message}`);
  } finally {
    button.disabled = false;
  }
}
