// Layouts for windows where the stacked one hides the car. Stacked, the top bar, the sliders and
// the toolbar come first and the top view starts at about y = 300–420 px (three sliders a row) or
// 750 (a phone: a slider a row); on a window under 620 px tall the view also grows to the right
// column's height (1000 px and more), with the car in its middle. On a phone, on its side or
// upright, in a course page's frame of 800 × 600 or in a laptop's browser window of 1280 × 600, a
// student steering sees no car on the first screen.
// - compact (short windows: a phone on its side, a course page's frame, a laptop's window):
//   the transport (play, step, reset, the steering input), the sliders and the toolbar head the
//   right-hand column, beside the top view, which fills the rest of the first screen and stays in
//   sight while the page scrolls (style.css, .is-compact);
// - narrow (a phone upright): the sliders come right after the top view, then the transport and
//   the toolbar, so that the car and the steering and Kl sliders share the first screen (the run
//   starts by itself; .is-narrow).
//
// The elements are moved in the document (not only drawn elsewhere), so that the order read and
// tabbed through is the order seen. Their listeners and state go with them; the focus is given
// back if it was inside.

/** The layouts, first match wins: a body class, where it applies, and which elements it moves. */
export const LAYOUTS = [
  {
    name: 'compact',
    media: '(min-width: 640px) and (max-height: 619.98px), (min-width: 640px) and (max-width: 860.98px) and (max-height: 760px)',
    moves: ['transport', 'sliders', 'toolbar'],
  },
  { name: 'narrow', media: '(max-width: 639.98px)', moves: ['sliders', 'transport', 'toolbar'] },
];

/**
 * Keeps the body class `is-<name>` of the layout that matches (LAYOUTS) and the places of the
 * elements it moves in step with the window: `elements[key]` at the start of `column` (in the
 * order of `moves`), or back where it was in the stacked layout. Also keeps the CSS variable
 * --above-layout (px) at `layout`'s distance from the page's top, so that the compact layout's top
 * view can fit the first screen exactly.
 */
export function compactLayout({ elements, column, layout, layouts = LAYOUTS }) {
  const body = document.body;
  const queries = layouts.map((l) => window.matchMedia(l.media));
  // Each element's place in the stacked layout: its parent and the node after it there.
  const homes = new Map(Object.values(elements).map((el) => [el, [el.parentNode, el.nextSibling]]));
  let current = null;
  const printing = window.matchMedia('print');
  const apply = () => {
    // Printing evaluates the queries against the sheet: the paper keeps the window's arrangement
    // (moved while the sheets were being laid out, the elements left a blank sheet at the end).
    if (printing.matches) return;
    const i = queries.findIndex((q) => q.matches);
    const next = i < 0 ? null : layouts[i];
    if (next === current) return;
    const focused = document.activeElement;
    const hadFocus = [...homes.keys()].some((el) => el.contains(focused));
    // Back to the stacked order (in reverse, so that each finds the node it went before), then moved.
    for (const [el, [parent, after]] of [...homes].reverse()) parent.insertBefore(el, after);
    if (next) column.prepend(...next.moves.map((key) => elements[key]));
    if (current) body.classList.remove('is-' + current.name);
    if (next) body.classList.add('is-' + next.name);
    current = next;
    if (hadFocus && document.activeElement !== focused) focused.focus({ preventScroll: true });
    measure();
  };
  const measure = () => {
    const value = Math.max(0, Math.round(layout.getBoundingClientRect().top + window.scrollY)) + 'px';
    if (body.style.getPropertyValue('--above-layout') !== value) body.style.setProperty('--above-layout', value);
  };
  // What is above the layout changes height: the top bar wrapping, a banner shown or hidden.
  const watch = new ResizeObserver(measure);
  for (let el = layout.previousElementSibling; el; el = el.previousElementSibling) watch.observe(el);
  for (const q of queries) q.addEventListener('change', apply);
  apply();
  measure();
}
