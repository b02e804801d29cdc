// The scripts that drive the page from outside the tests: `npm run bench`'s frame run
// (bench/wasm-bench.mjs) and the README's screenshot (scripts/screenshot.mjs). Both wait for the
// page to run and press its buttons, so a change of the page's markup can break them while every
// other test passes: Play's state moved from aria-pressed to data-running, after which the bench
// waited 30 s for a page it took for paused and failed, and the screenshot script pressed Play on
// a running page, paused it, and then waited in vain for the simulated time to pass 9 s.
import { test, expect } from '@playwright/test';
import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');

/** Runs `node ...args` in the project folder; resolves to {code, out}. */
function run(args, timeoutMs) {
  return new Promise((resolve) => {
    const child = spawn(process.execPath, args, { cwd: root, stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    child.stdout.on('data', (d) => (out += d));
    child.stderr.on('data', (d) => (out += d));
    const timer = setTimeout(() => child.kill('SIGKILL'), timeoutMs);
    child.on('exit', (code) => {
      clearTimeout(timer);
      resolve({ code, out });
    });
  });
}

let dir;
test.beforeAll(() => {
  dir = mkdtempSync(join(process.env.TMPDIR || '/tmp', 'fourws-scripts-'));
});
test.afterAll(() => rmSync(dir, { recursive: true, force: true }));

test('the screenshot script catches the ramp running and writes a picture of it', async () => {
  test.setTimeout(90_000);
  const png = join(dir, 'shot.png');
  const { code, out } = await run(['scripts/screenshot.mjs', '--out', png], 80_000);
  expect(code, out).toBe(0);
  expect(out).toContain('wrote');
  const bytes = readFileSync(png);
  expect(bytes.subarray(1, 4).toString()).toBe('PNG');
  expect(statSync(png).size).toBeGreaterThan(50_000); // a drawn page, not a blank one
});

test("the bench's frame run finds the page running and times every prediction mode", async () => {
  test.setTimeout(120_000);
  const json = join(dir, 'frames.json');
  const { code, out } = await run(
    ['bench/wasm-bench.mjs', '--root', 'dist', '--no-wasm', '--no-floor', '--frames-s', '2', '--warm-s', '0', '--out', json], 110_000);
  expect(code, out).toBe(0);
  const report = JSON.parse(readFileSync(json, 'utf8'));
  expect(report.frames.vehicles).toBe(4);
  expect(report.frames.errors).toEqual([]);
  for (const mode of ['off', 'drag', 'always']) {
    const m = report.frames.modes[mode];
    expect(m.frames, mode).toBeGreaterThan(30);
    expect(m.p99Ms, mode).toBeGreaterThan(0);
    expect(m.trace.frameTask.n, mode).toBeGreaterThan(30);
  }
});
