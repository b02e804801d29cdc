// Text that changes many times a second (readouts, slider values, the simulated time). Setting
// textContent removes the element's text node and inserts a new one, even for the same text: the
// new node needs a style recalculation and its parent a new layout. Changing the data of the text
// node already there only lays that text out again.

/** Shows `text` in `el`, changing its one text node in place where it has one; nothing if unchanged. */
export function setLiveText(el, text) {
  const t = el.firstChild;
  if (t !== null && t.nodeType === Node.TEXT_NODE && t.nextSibling === null) {
    if (t.data !== text) t.data = text;
  } else if (el.textContent !== text) {
    el.textContent = text;
  }
}
