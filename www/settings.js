// The student's settings: numeric or symbolic parameters (the mode switch) and the significant digits of the
// displayed coefficients (kept in page.settings, read by texflow.js).

import { refreshDigits } from './classroom.js';
import { setDigits } from './texflow.js';
import { renderTex } from './tex.js';
import { $ } from './dom.js';

/** The generate options the mode switch asks for. */
export function currentOptions() {
  return {
    symbolic: document.querySelector('input[name=mode]:checked')?.value === 'symbolic',
    floatingBase: !!$('floating-base')?.checked,
  };
}

/** The digits selector: every rendered expression again at the new precision. */
export function rerenderDigits() {
  setDigits($('digits').value);
  refreshDigits();
  for (const t of document.querySelectorAll('.tex-rendered')) if (t._tex && t.isConnected) renderTex(t, t._tex);
}
