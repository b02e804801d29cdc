// The page's code keeps to what the strict Content-Security-Policy allows and never turns data into
// markup or code: no innerHTML / outerHTML / insertAdjacentHTML / document.write / eval / new Function
// / string timers / javascript: URLs / srcdoc / createContextualFragment in web/**/*.js (the page's
// own modules, and the generated pkg/ and vendor/ when built), except the allow-list below, each
// entry with its justification. And the new code paths (wide range, banners, the out-of-range
// readouts) run under the strict CSP header without a violation. (The experiments page under the
// strict CSP is tested in experiments.spec.mjs.)
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { test, expect } from '@playwright/test';
import { watchPage } from './helpers/page-watch.mjs';
import { startServer } from './helpers/server.mjs';
import { setRunning, readouts, expectSaneReadouts } from './helpers/sim-page.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const web = join(root, 'web');

const FORBIDDEN = [
  ['innerHTML', /\binnerHTML\b/],
  ['outerHTML', /\bouterHTML\b/],
  ['insertAdjacentHTML', /\binsertAdjacentHTML\b/],
  ['document.write', /\bdocument\s*\.\s*write(ln)?\b/],
  ['eval', /(^|[^.\w$])eval\s*\(/],
  ['new Function', /\bnew\s+Function\s*\(/],
  ['Function(…)', /(^|[^.\w$])Function\s*\(\s*['"`]/],
  ['string timer', /\bset(Timeout|Interval)\s*\(\s*['"`]/],
  ['javascript: URL', /javascript:/i],
  ['srcdoc', /\bsrcdoc\b/],
  ['createContextualFragment', /\bcreateContextualFragment\b/],
  ['DOMParser', /\bDOMParser\b/],
];

// "path relative to web/ :: token" → why it is safe. Keep it empty unless there is a real need; an
// entry that no longer matches anything fails the test too (so the list cannot go stale).
const ALLOW = new Map([
  // e.g. ['vendor/some-lib.js :: innerHTML', 'sets a constant string, never data (checked: line N)'],
]);

function jsFiles(dir) {
  const out = [];
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) out.push(...jsFiles(p));
    else if (/\.(m?js)$/.test(name)) out.push(p);
  }
  return out;
}

/** The code without its comments (strings kept: a forbidden word in a string is suspicious too). */
function stripComments(src) {
  let out = '';
  let i = 0;
  let quote = null;
  while (i < src.length) {
    const c = src[i], d = src[i + 1];
    if (quote) {
      out += c;
      if (c === '\\') {
        out += d ?? '';
        i += 2;
        continue;
      }
      if (c === quote) quote = null;
      i++;
    } else if (c === '/' && d === '/') {
      while (i < src.length && src[i] !== '\n') i++;
    } else if (c === '/' && d === '*') {
      const end = src.indexOf('*/', i + 2);
      const skipped = src.slice(i, end < 0 ? src.length : end + 2);
      out += skipped.replace(/[^\n]/g, ' '); // keep the line numbers
      i = end < 0 ? src.length : end + 2;
    } else {
      if (c === '"' || c === "'" || c === '`') quote = c;
      out += c;
      i++;
    }
  }
  return out;
}

test('no page code turns data into markup or code (innerHTML, eval, new Function, …)', () => {
  const files = jsFiles(web);
  expect(files.length, 'web/**/*.js found').toBeGreaterThan(10);
  expect(files.some((f) => f.endsWith('app.js'))).toBe(true);
  const hits = [];
  const used = new Set();
  for (const f of files) {
    const rel = relative(web, f).split('\\').join('/');
    const lines = stripComments(readFileSync(f, 'utf8')).split('\n');
    for (const [name, re] of FORBIDDEN) {
      lines.forEach((line, k) => {
        if (!re.test(line)) return;
        const key = rel + ' :: ' + name;
        if (ALLOW.has(key)) {
          used.add(key);
          return;
        }
        hits.push(`web/${rel}:${k + 1}: ${name}: ${line.trim().slice(0, 160)}`);
      });
    }
  }
  expect(hits, `forbidden in page code (use textContent / createElement; or justify it in ALLOW):\n  ${hits.join('\n  ')}`).toEqual([]);
  for (const [key, why] of ALLOW) {
    expect(why.trim().length, `ALLOW entry ${key} needs its justification`).toBeGreaterThan(10);
    expect(used.has(key), `ALLOW entry ${key} matches nothing any more: remove it`).toBe(true);
  }
});

test('the checker itself: it finds each forbidden form and ignores comments', () => {
  const find = (src) => FORBIDDEN.filter(([, re]) => stripComments(src).split('\n').some((l) => re.test(l))).map(([n]) => n);
  expect(find('el.innerHTML = x;')).toEqual(['innerHTML']);
  expect(find("el['outerHTML'] = x;")).toEqual(['outerHTML']);
  expect(find('document.write(x)')).toEqual(['document.write']);
  expect(find('eval(x)')).toEqual(['eval']);
  expect(find('const f = new Function("a", body);')).toContain('new Function');
  expect(find("const g = Function('return 1');")).toEqual(['Function(…)']);
  expect(find("setTimeout('go()', 10)")).toEqual(['string timer']);
  expect(find('a.href = "javascript:void 0"')).toEqual(['javascript: URL']);
  expect(find('// never innerHTML here\n/* nor eval(x) */ const a = 1;')).toEqual([]);
  expect(find("const s = 'wasm-unsafe-eval'; x.evaluate(1); setTimeout(() => 1, 5);")).toEqual([]);
});

test('no inline script, style or handler in the pages (the strict CSP would block them)', () => {
  for (const name of readdirSync(web).filter((n) => n.endsWith('.html'))) {
    const html = readFileSync(join(web, name), 'utf8');
    expect(html, `${name}: inline <script>`).not.toMatch(/<script(?![^>]*\bsrc=)[^>]*>/i);
    expect(html, `${name}: <style>`).not.toMatch(/<style[\s>]/i);
    expect(html, `${name}: style=""`).not.toMatch(/\sstyle\s*=/i);
    expect(html, `${name}: on…="" handler`).not.toMatch(/\son[a-z]+\s*=/i);
    expect(html, `${name}: its own CSP`).toContain("script-src 'self' 'wasm-unsafe-eval'");
  }
});

test('under the strict CSP header: wide range, the banners and out-of-range readouts, with no violation', async ({ page }, testInfo) => {
  const server = await startServer({ csp: true });
  try {
    const watch = await watchPage(page, server.url);
    const res = await page.goto(server.url + '?wide=1&steer=68.75&speed=60');
    expect(res?.headers()['content-security-policy']).toContain("script-src 'self' 'wasm-unsafe-eval'");
    await expect(page.getByTestId('play')).toBeEnabled({ timeout: 30_000 });
    await expect(page.getByTestId('wide-range')).toBeChecked();
    await setRunning(page, true, { strict: false });
    const seen = new Set();
    for (let k = 0; k < 10; k++) {
      await page.evaluate(() => window.fourws.fastForward(2));
      const b = await page.locator('#status-banner').getAttribute('data-status');
      if (b) seen.add(b);
      if ((await page.getByTestId('play').getAttribute('data-running')) === 'false') await setRunning(page, true, { strict: false });
    }
    expect([...seen].filter((s) => s !== '0').length, `some banner appeared: ${[...seen]}`).toBeGreaterThan(0);
    await setRunning(page, false);
    expectSaneReadouts(await readouts(page), 'under the strict CSP');
    await page.screenshot({ path: testInfo.outputPath('csp-extreme.png') });
    watch.expectClean('the page under the strict CSP at the extremes');
    // And the same site's experiments page (fuller test: experiments.spec.mjs).
    const exp = await page.context().newPage();
    const watchExp = await watchPage(exp, server.url);
    await exp.goto(server.url + 'experiments.html');
    await expect(exp.getByTestId('exp-status')).toHaveText('ready', { timeout: 30_000 });
    expect(await exp.evaluate(() => window.fourwsExperiments.mode)).toBe('worker');
    watchExp.expectClean('the experiments page under the strict CSP');
  } finally {
    await server.close();
  }
});
