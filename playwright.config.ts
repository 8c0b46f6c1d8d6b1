import { defineConfig, devices } from '@playwright/test';
import { resolveChromiumExecutable } from './tests/e2e/support/browser';

const executablePath = resolveChromiumExecutable();
/** $E2E_PORT lets two runs (with their own $ARCBALL_OUT_DIR) go at once. */
const PORT = Number(process.env['E2E_PORT'] || 4173);

export default defineConfig({
  testDir: 'tests/e2e',
  // Beside the build folder, so parallel runs (E2E_PORT, ARCBALL_OUT_DIR) do not delete each other's results.
  outputDir: process.env['ARCBALL_OUT_DIR'] ? `${process.env['ARCBALL_OUT_DIR']}-results` : 'test-results',
  fullyParallel: true,
  forbidOnly: !!process.env['CI'],
  retries: 0,
  workers: 2, // the machines here have 2 cores
  reporter: process.env['CI'] ? [['list']] : [['list'], ['html', { open: 'never' }]],
  timeout: 30_000,
  expect: { timeout: 10_000 },
  use: {
    baseURL: `http://127.0.0.1:${PORT}/`,
    trace: 'retain-on-failure',
    ...devices['Desktop Chrome'],
    launchOptions: {
      // A system Chromium where Playwright's own is not installed (see tests/e2e/support/browser.ts).
      ...(executablePath ? { executablePath } : {}),
      args: [
        '--no-sandbox',
        '--disable-gpu',
        '--disable-quic',
        '--no-first-run',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
        '--enable-unsafe-swiftshader',
      ],
    },
  },
  // The app built from the current sources, then served as a course site would serve it. Never an older build or a
  // server already running: the run always tests what is in the working tree.
  projects: [
    { name: 'main', testIgnore: /load-a-large-file\.spec\.ts/ },
    // Measures the page's long tasks: run after the rest, alone, so that other tests' browsers on the same 2 cores do
    // not lengthen them (a busy machine made 51–160 ms tasks out of the page's 20–40 ms ones).
    { name: 'alone', testMatch: /load-a-large-file\.spec\.ts/, dependencies: ['main'] },
  ],
  webServer: {
    // As `npm run build:app`, then preview. --bypass-lock: Vite refuses a second build or preview of the same project at
    // once, even into another build folder (parallel runs each have their own $ARCBALL_OUT_DIR).
    command: `npx vite build --bypass-lock && npx vite build --mode element --bypass-lock && npx vite preview --port ${PORT} --strictPort --host 127.0.0.1 --bypass-lock`,
    url: `http://127.0.0.1:${PORT}/`,
    reuseExistingServer: false,
    timeout: 180_000,
  },
});
