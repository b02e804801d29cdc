#!/usr/bin/env node
// Copy the page (web/, with its generated pkg/ and vendor/) into a fresh dist/
// and check that the result is a self-contained static site:
//   - index.html exists;
//   - every resource path in HTML, CSS and JS module imports is relative
//     (no leading "/", so the site works under any sub-path);
//   - nothing is loaded from another origin (no "http://", "https://", "//");
//   - nothing the strict CSP (default-src 'self'; script-src 'self'
//     'wasm-unsafe-eval'; style-src 'self') blocks: no inline <script>,
//     <style>, style="" or on*="" handlers in HTML.
//
//   node scripts/assemble-dist.mjs SRC DEST      (paths relative to the repo root)
//
// Skipped when copying: dotfiles, TypeScript declarations (*.d.ts).
import { cpSync, existsSync, mkdirSync, readdirSync, readFileSync, renameSync, rmSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve, extname } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const [srcArg = 'web', destArg = 'dist'] = process.argv.slice(2);
const src = resolve(root, srcArg);
const dest = resolve(root, destArg);

function fail(msg) {
  console.error(`fourws: ERROR: ${msg}`);
  process.exit(1);
}

if (!existsSync(join(src, 'index.html'))) fail(`${relative(root, src)}/index.html is missing`);

const staging = `${dest}.tmp-${process.pid}`;
rmSync(staging, { recursive: true, force: true });
mkdirSync(staging, { recursive: true });
cpSync(src, staging, {
  recursive: true,
  filter: (from) => {
    const name = from.split(/[\\/]/).pop();
    if (from !== src && name.startsWith('.')) return false;
    if (name.endsWith('.d.ts')) return false;
    return true;
  },
});

function* walk(dir) {
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) yield* walk(p);
    else yield p;
  }
}

const problems = [];
const note = (file, text, what) => {
  const at = text ? ` (${text.length > 120 ? `${text.slice(0, 117)}...` : text})` : '';
  problems.push(`${relative(staging, file)}: ${what}${at}`);
};

// A resource reference is fine when it is relative to the page, or data:/blob:.
function checkRef(file, ref, context) {
  const r = ref.trim();
  if (r === '' || r.startsWith('#')) return;
  if (/^(data|blob):/i.test(r)) return;
  if (/^[a-z][a-z0-9+.-]*:/i.test(r) || r.startsWith('//')) {
    note(file, context, `loads "${r}" from another origin (the site must be self-contained)`);
  } else if (r.startsWith('/')) {
    note(file, context, `uses the absolute path "${r}" (use a relative path so the site works under a sub-path)`);
  }
}

function checkHtml(file, html) {
  const noComments = html.replace(/<!--[\s\S]*?-->/g, '');
  for (const m of noComments.matchAll(/<(script|link|img|source|iframe|embed|object|audio|video|track|input)\b([^>]*)>/gi)) {
    const tag = m[1].toLowerCase();
    const attrs = m[2];
    for (const a of attrs.matchAll(/\b(src|href|data|poster|srcset)\s*=\s*("([^"]*)"|'([^']*)'|([^\s>]+))/gi)) {
      const value = a[3] ?? a[4] ?? a[5] ?? '';
      const attr = a[1].toLowerCase();
      // <link rel="canonical"> and similar are not loaded; stylesheets, icons, preloads are.
      if (tag === 'link' && !/\brel\s*=\s*["']?[^"'>]*(stylesheet|icon|preload|modulepreload|manifest|prefetch)/i.test(attrs)) continue;
      if (attr === 'srcset') value.split(',').forEach((part) => checkRef(file, part.trim().split(/\s+/)[0], m[0]));
      else checkRef(file, value, m[0]);
    }
  }
  for (const m of noComments.matchAll(/<script\b([^>]*)>([\s\S]*?)<\/script>/gi)) {
    const attrs = m[1];
    const body = m[2];
    const type = /\btype\s*=\s*["']?([^"'\s>]+)/i.exec(attrs)?.[1]?.toLowerCase() ?? '';
    const dataBlock = type !== '' && !['module', 'text/javascript', 'application/javascript', 'importmap'].includes(type);
    if (!/\bsrc\s*=/i.test(attrs) && body.trim() !== '' && !dataBlock) {
      note(file, m[0].slice(0, 80), 'has an inline <script>, which the strict CSP blocks (move it to a .js file)');
    }
  }
  if (/<style\b/i.test(noComments)) note(file, '', 'has an inline <style>, which the strict CSP blocks (use a .css file)');
  for (const tag of noComments.matchAll(/<[a-z][^>]*>/gi)) {
    // Attribute values are skipped over, so text inside them cannot match.
    const attrs = tag[0].replace(/=\s*("[^"]*"|'[^']*')/g, '=""');
    for (const a of attrs.matchAll(/\s(style|on[a-z]+)\s*=/gi)) {
      note(file, tag[0], `has an inline ${a[1]}="" attribute, which the strict CSP blocks`);
    }
  }
  for (const m of noComments.matchAll(/<base\b[^>]*>/gi)) note(file, m[0], 'has a <base> element (breaks sub-path hosting)');
}

function checkJs(file, js) {
  // Static imports / re-exports:  import x from '...';  import '...';  export * from '...'
  const specs = [
    /\bimport\s+(?:[\w*{}\s,$]+?\s+from\s+)?["']([^"']+)["']/g,
    /\bexport\s+(?:\*|\{[^}]*\})\s*(?:as\s+\w+\s+)?from\s+["']([^"']+)["']/g,
    /\bimport\s*\(\s*["']([^"']+)["']\s*\)/g,
  ];
  for (const re of specs) {
    for (const m of js.matchAll(re)) {
      const spec = m[1];
      if (spec.startsWith('./') || spec.startsWith('../')) continue;
      if (/^[a-z][a-z0-9+.-]*:/i.test(spec) || spec.startsWith('/')) checkRef(file, spec, m[0]);
      else note(file, m[0], `imports the bare specifier "${spec}" (browsers need a relative path like ./vendor/...)`);
    }
  }
}

function checkCss(file, css) {
  const noComments = css.replace(/\/\*[\s\S]*?\*\//g, '');
  for (const m of noComments.matchAll(/url\(\s*(?:"([^"]*)"|'([^']*)'|([^)]*))\s*\)/gi)) {
    checkRef(file, m[1] ?? m[2] ?? m[3] ?? '', m[0]);
  }
  for (const m of noComments.matchAll(/@import\s+["']([^"']+)["']/gi)) checkRef(file, m[1], m[0]);
}

for (const file of walk(staging)) {
  const ext = extname(file).toLowerCase();
  if (!['.html', '.htm', '.js', '.mjs', '.css'].includes(ext)) continue;
  const text = readFileSync(file, 'utf8');
  if (ext === '.html' || ext === '.htm') checkHtml(file, text);
  else if (ext === '.css') checkCss(file, text);
  else checkJs(file, text);
}

if (problems.length) {
  rmSync(staging, { recursive: true, force: true });
  fail(`the site in ${relative(root, src)}/ is not self-contained:\n  ${problems.join('\n  ')}`);
}

rmSync(dest, { recursive: true, force: true });
renameSync(staging, dest);
