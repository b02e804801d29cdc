// A finger that lands on a range slider may only be scrolling the page past it, yet the browser
// moves the thumb to where it lands at once (on a phone the sliders span the screen, so a swipe up
// the page reset Kl or the steer, and ended a preset). The value, and the grab, wait until the
// finger moves sideways or lifts where it landed (a tap); when the browser takes the swipe as a
// scroll (pointercancel), the slider is left as it was. Mouse, pen and keys are untouched.

/**
 * Guards `input` (type=range). `onGrab(valueBefore)` runs when a touch turns out to mean the
 * slider, and at once for a mouse or pen; the held-back value then arrives as an ordinary
 * `input` event. Call before adding the input's own listeners.
 */
export function guardSliderTouch(input, onGrab) {
  let touch = null;
  // Capture at the target runs before the input's other listeners.
  input.addEventListener('input', (e) => {
    if (!touch || touch.decided) return;
    touch.pending = input.value;
    input.value = touch.before;
    e.stopImmediatePropagation();
  }, { capture: true });
  input.addEventListener('pointerdown', (down) => {
    if (down.pointerType !== 'touch') {
      if (onGrab) onGrab(Number(input.value));
      return;
    }
    const t = { x: down.clientX, y: down.clientY, before: input.value, pending: null, decided: false };
    touch = t;
    const decide = () => {
      t.decided = true;
      if (onGrab) onGrab(Number(t.before));
      if (t.pending !== null && t.pending !== input.value) {
        input.value = t.pending;
        input.dispatchEvent(new Event('input', { bubbles: true }));
      }
    };
    const move = (e) => {
      const dx = Math.abs(e.clientX - t.x);
      if (!t.decided && dx >= 6 && dx > Math.abs(e.clientY - t.y)) decide();
    };
    const end = (e) => {
      input.removeEventListener('pointermove', move);
      input.removeEventListener('pointerup', end);
      input.removeEventListener('pointercancel', end);
      if (e.type === 'pointerup' && !t.decided) decide();
      if (touch === t) touch = null;
    };
    input.addEventListener('pointermove', move);
    input.addEventListener('pointerup', end);
    input.addEventListener('pointercancel', end);
  });
}
