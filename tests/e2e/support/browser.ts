/**
 * Which Chromium the browser tests use: Playwright's own if it is installed, else a system one
 * ($CHROMIUM_PATH, then the usual paths). Used by playwright.config.ts.
 */

import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { chromium } from '@playwright/test';

export type ChromiumChoice =
  | { kind: 'playwright'; path: string }
  | { kind: 'system'; path: string }
  | { kind: 'none'; tried: string[] };

export const SYSTEM_CHROMIUM_PATHS = [
  '/usr/bin/chromium',
  '/usr/bin/chromium-browser',
  '/usr/bin/google-chrome',
  '/usr/bin/google-chrome-stable',
  '/Applications/Google Chrome.app/Contents/MacOS/Google Chrome',
];

export function findChromium(): ChromiumChoice {
  const fromEnv = process.env['CHROMIUM_PATH'];
  if (fromEnv) {
    if (!existsSync(fromEnv)) throw new Error(`CHROMIUM_PATH is set to ${fromEnv}, but no file is there.`);
    return { kind: 'system', path: fromEnv };
  }
  const own = chromium.executablePath();
  if (own && existsSync(own)) return { kind: 'playwright', path: own };
  const system = SYSTEM_CHROMIUM_PATHS.find((p) => existsSync(p));
  if (system) return { kind: 'system', path: system };
  return { kind: 'none', tried: [own, ...SYSTEM_CHROMIUM_PATHS] };
}

/**
 * The launch options' executablePath for the Chromium to use (undefined: Playwright's own). When none is found,
 * tries `npx playwright install chromium` once; if that fails too, throws with what to do.
 */
export function resolveChromiumExecutable(): string | undefined {
  let choice = findChromium();
  if (choice.kind === 'none') {
    console.warn('No Chromium found; trying `npx playwright install chromium` ...');
    const install = spawnSync('npx', ['playwright', 'install', 'chromium'], { stdio: 'inherit' });
    choice = findChromium();
    if (choice.kind === 'none') {
      throw new Error(
        [
          `The browser tests need Chromium, and none was found (looked at: ${choice.tried.join(', ')}),`,
          `and \`npx playwright install chromium\` ${install.status === 0 ? 'did not provide one' : 'failed'}.`,
          'Get one in either way, then run `npm test` again:',
          '  - Debian/Ubuntu: sudo apt-get install chromium   (then it is found at /usr/bin/chromium)',
          '  - anywhere with network access to the Playwright CDN: npx playwright install chromium',
          '  - or set CHROMIUM_PATH to the Chromium or Chrome executable you have.',
        ].join('\n'),
      );
    }
  }
  return choice.kind === 'system' ? choice.path : undefined;
}
