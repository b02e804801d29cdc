// A decimal comma typed or pasted into a number field is read as the decimal point. Chromium's
// number fields drop a typed "," whatever the language, so "0,3" (as much of Europe writes it)
// became 3 without a word; here the comma is turned into "." as it goes in. Text that already
// holds a point ("1,160.5", a thousands separator) is left alone: the field then refuses it.

/** Installs the listener once on `root` (the document: every number field, built now or later). */
export function acceptDecimalComma(root = document) {
  root.addEventListener('beforeinput', (e) => {
    const field = e.target;
    if (!(field instanceof HTMLInputElement) || field.type !== 'number') return;
    const text = e.inputType === 'insertFromPaste' || e.inputType === 'insertFromDrop'
      ? e.dataTransfer && e.dataTransfer.getData('text/plain')
      : e.data;
    if (!text || !text.includes(',') || text.includes('.')) return;
    e.preventDefault();
    // execCommand inserts at the caret and keeps the field's undo history; number fields have
    // no selection API to do it by hand.
    document.execCommand('insertText', false, text.replace(/,/g, '.').trim());
  });
}
