// Runs only in browsers without ES-module support (the page's real code is an ES module).
(function () {
  var title = document.getElementById('boot-title');
  var detail = document.getElementById('boot-detail');
  var box = document.getElementById('boot');
  if (box) { box.className = 'boot boot-error'; }
  if (title) { title.textContent = 'This browser is too old for the simulator.'; }
  if (detail) {
    detail.textContent = 'The simulator needs JavaScript modules and WebAssembly. ' +
      'Please open this page in a current version of Chrome, Edge, Firefox or Safari.';
  }
})();
