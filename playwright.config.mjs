// Playwright: end-to-end tests of the built site (dist/) in Debian's Chromium.
//
//   npm test -- e2e                 (builds nothing: run `npm run build` first)
//   npx playwright test             (same, directly)
//
// Never run `npx playwright install`: the browser is /usr/bin/chromium from apt.
import { mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { defineConfig, devices } from '@playwright/test';

const root = dirname(fileURLToPath(import.meta.url));

// Keep browser profiles and temp files inside the ignored .cache/ folder.
const cache = join(root, '.cache');
for (const [name, dir] of [
  ['TMPDIR', 'tmp'],
  ['XDG_CONFIG_HOME', 'config'],
  ['XDG_CACHE_HOME', 'xdg-cache'],
]) {
  if (!process.env[name]?.startsWith(cache)) process.env[name] = join(cache, dir);
  mkdirSync(process.env[name], { recursive: true });
}

// scripts/test.sh picks a free port and exports it; the workers inherit it.
const port = Number(process.env.FOURWS_TEST_PORT || 18080);
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--headless',
  '--disable-gpu',
  '--disable-dev-shm-usage',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
];

export default defineConfig({
  testDir: 'tests',
  testMatch: '**/*.spec.{mjs,js}',
  outputDir: 'test-results',
  workers: 1,
  fullyParallel: false,
  forbidOnly: !!process.env.CI,
  retries: 0,
  timeout: 60_000,
  expect: { timeout: 10_000 },
  reporter: [['list']],
  use: {
    baseURL: `http://127.0.0.1:${port}/`,
    screenshot: 'only-on-failure',
    trace: 'off',
    video: 'off',
  },
  projects: [
    {
      name: 'chromium',
      use: {
        ...devices['Desktop Chrome'],
        channel: undefined,
        launchOptions: {
          executablePath: process.env.FOURWS_CHROMIUM || '/usr/bin/chromium',
          args: CHROMIUM_ARGS,
        },
      },
    },
  ],
  webServer: {
    command: `node scripts/serve.mjs --root dist --port ${port}`,
    url: `http://127.0.0.1:${port}/`,
    cwd: root,
    reuseExistingServer: false,
    timeout: 30_000,
    stdout: 'ignore',
    stderr: 'pipe',
  },
});
