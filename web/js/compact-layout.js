// The compact layout, for a window too short for the stacked one: a phone on its side, a course
// page's frame of 800 × 600, a small laptop window. Stacked, the top bar, the sliders and the
// toolbar come first and the top view starts at about y = 420 px, below the first screen: a
// student steering sees no car. Compact, the transport (play, step, reset, the steering input),
// the sliders and the toolbar head the right-hand column, beside the top view, which fills the
// rest of the first screen and stays in sight while the page scrolls (style.css, .is-compact).
//
// They are moved in the document (not only drawn elsewhere), so that the order read and tabbed
// through is the order seen. Their listeners and state go with them; the focus is given back if it
// was inside.

/** Where the compact layout applies: short windows, and narrow ones no taller than a course frame. */
export const COMPACT_MEDIA =
  '(min-width: 640px) and (max-height: 500px), (min-width: 640px) and (max-width: 860.98px) and (max-height: 760px)';

/**
 * Keeps `body.is-compact` and the place of `moved` (elements, in order) in step with COMPACT_MEDIA:
 * at the start of `column` when it matches, else back where each was. Also keeps the CSS variable
 * --above-layout (px) at `layout`'s distance from the page's top, so that the top view can fit
 * the first screen exactly.
 */
export function compactLayout({ moved, column, layout, media = COMPACT_MEDIA }) {
  const query = window.matchMedia(media);
  const body = document.body;
  // Each element's place in the stacked layout: its parent and the element after it there.
  const homes = moved.map((el) => [el.parentNode, el.nextSibling]);
  const apply = () => {
    const on = query.matches;
    if (on === body.classList.contains('is-compact')) return;
    const focused = document.activeElement;
    const hadFocus = moved.some((el) => el.contains(focused));
    if (on) column.prepend(...moved);
    else moved.forEach((el, i) => homes[i][0].insertBefore(el, homes[i][1]));
    body.classList.toggle('is-compact', on);
    if (hadFocus && document.activeElement !== focused) focused.focus({ preventScroll: true });
    measure();
  };
  const measure = () => {
    const px = Math.max(0, Math.round(layout.getBoundingClientRect().top + window.scrollY));
    const value = px + 'px';
    if (body.style.getPropertyValue('--above-layout') !== value) body.style.setProperty('--above-layout', value);
  };
  // What is above the layout changes height: the top bar wrapping, a banner shown or hidden.
  const watch = new ResizeObserver(measure);
  for (let el = layout.previousElementSibling; el; el = el.previousElementSibling) watch.observe(el);
  query.addEventListener('change', apply);
  apply();
  measure();
}
