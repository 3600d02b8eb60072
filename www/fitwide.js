// Wide matrices fit their column, or say that they scroll: a matrix wider than its box is set in smaller type
// (down to MIN_SCALE), and what is still wider gets a visible scroll bar, an edge shadow and a "scroll →" hint
// (data-fit: "fits", "smaller" or "scrolls"). Again when the box changes width.

const MIN_SCALE = 0.7;
const watched = new WeakSet();
const observer = typeof ResizeObserver === 'function' ? new ResizeObserver((entries) => {
  for (const e of entries) fitWide(e.target);
}) : null;

/** Fit `box` (an element with overflow-x: auto holding one wide child) to its width. */
export function fitWide(box) {
  if (!box?.isConnected) return;
  box.style.fontSize = '';
  let scale = 1;
  while (box.scrollWidth > box.clientWidth + 1 && scale > MIN_SCALE + 1e-9) {
    scale = Math.max(MIN_SCALE, scale - 0.1);
    box.style.fontSize = `${scale * 100}%`;
  }
  const scrolls = box.scrollWidth > box.clientWidth + 1;
  box.dataset.fit = scrolls ? 'scrolls' : scale < 1 ? 'smaller' : 'fits';
  box.classList.toggle('scrolls', scrolls);
  let hint = box.nextElementSibling?.classList.contains('scroll-hint') ? box.nextElementSibling : null;
  if (scrolls && !hint) {
    hint = document.createElement('p');
    hint.className = 'scroll-hint note';
    hint.textContent = 'wider than the page: scroll sideways →';
    box.after(hint);
  }
  if (hint) hint.hidden = !scrolls;
  if (observer && !watched.has(box)) {
    watched.add(box);
    observer.observe(box);
  }
}
