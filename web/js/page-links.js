// The live simulator and the experiments page link to each other. Each link carries the other
// page's settings as this tab last left them (sessionStorage, written whenever a page writes its
// address), so that a visit to the experiments and back keeps the set-up. Before, the links went
// to the bare pages: in a course page's frame, with no Back button in sight, the set-up was lost.

const KEY = 'fourws:settings:';

/**
 * The storage key of `page`'s settings in this browsing context. Every same-origin frame of a tab
 * shares one sessionStorage, so two simulators on one course page would take each other's
 * set-up: the key carries the frame's name, which lasts while the frame navigates (a name the
 * embedding page gave is kept; a nameless frame or tab gets one).
 */
function keyOf(page) {
  if (!window.name) window.name = 'fourws-' + Math.random().toString(36).slice(2, 12);
  return KEY + window.name + ':' + page;
}

/** Remembers `search` (a location.search) as the settings of `page` ('live' or 'experiments'). */
export function rememberSettings(page, search) {
  try {
    sessionStorage.setItem(keyOf(page), search);
  } catch {
    // Storage switched off: the links stay plain.
  }
}

/**
 * Points the links to `file` ("index.html", "experiments.html") at it with `page`'s remembered
 * settings. Only a query rebuilt by URLSearchParams goes into the link (never a path or a scheme);
 * the page that opens it checks every value as it does any address.
 */
export function linkWithSettings(page, file) {
  pointLinks(page, file);
  // A page back from the back/forward cache runs no module again: its links would be as it left.
  addEventListener('pageshow', (e) => {
    if (e.persisted) pointLinks(page, file);
  });
}

function pointLinks(page, file) {
  let search = '';
  try {
    search = sessionStorage.getItem(keyOf(page)) || '';
  } catch {
    return;
  }
  const query = new URLSearchParams(search).toString().replace(/%2C/g, ',');
  for (const a of document.querySelectorAll(`a[href="${file}"], a[data-page-link="${file}"]`)) {
    a.dataset.pageLink = file;
    a.setAttribute('href', file + (query ? '?' + query : ''));
  }
}
