// A classic script, run before the page's modules, for the two common cases in which a browser
// refuses those modules without a word on the page: the page opened from a file:// address (a
// double-clicked dist/index.html), or embedded in a sandboxed frame without allow-same-origin
// (its origin is then opaque, and modules need CORS). It says so at once, instead of leaving
// "Loading…" up. The body class that hides what cannot work comes from data-fail-class.
(function () {
  var failClass = (document.currentScript && document.currentScript.getAttribute('data-fail-class')) || '';
  var fileUrl = location.protocol === 'file:';
  var opaque = !fileUrl && self.origin === 'null';
  if (!fileUrl && !opaque) return;
  var title = fileUrl ? 'Open this page from a web server.' : 'The frame this page is in blocks its scripts.';
  var detail = fileUrl
    ? 'Browsers do not run a page\'s JavaScript modules from a file:// address, and this simulator is made of them. ' +
      'In the project folder, npm start builds the site, serves it and prints its address. Or serve the dist/ folder ' +
      'with any static web server (for example python3 -m http.server, run inside it) and open the address it prints.'
    : 'The page is embedded in a sandboxed frame without allow-same-origin, so the browser will not load its ' +
      'JavaScript modules. The embedding page\'s iframe needs sandbox="allow-scripts allow-same-origin", or no ' +
      'sandbox attribute.';
  function show() {
    var box = document.getElementById('boot');
    if (!box) return;
    box.hidden = false;
    box.className = 'boot boot-error';
    document.getElementById('boot-title').textContent = title;
    document.getElementById('boot-detail').textContent = detail;
    document.getElementById('boot-hint').textContent = '';
    if (failClass) document.body.classList.add(failClass);
  }
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', show);
  else show();
})();
