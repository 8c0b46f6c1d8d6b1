/**
 * A teacher double-clicks dist/index.html: the browser opens it as file://, where it runs no module script. The page
 * says, in the page, that it must be served over http, and how.
 */

import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { expect, test } from './support/fixtures';

/** The build the e2e run serves (playwright.config.ts builds into $ARCBALL_OUT_DIR, default dist/). */
const BUILD = path.resolve(process.env['ARCBALL_OUT_DIR'] || 'dist');

test('dist/index.html opened from disk says it must be served over http, with the command', async ({ page, consoleProblems }) => {
  await page.goto(pathToFileURL(path.join(BUILD, 'index.html')).href);
  const notice = page.getByRole('alert').filter({ has: page.getByRole('heading', { name: /must be served over http/ }) });
  await expect(notice).toBeVisible();
  await expect(notice).toContainText('python3 -m http.server');
  await expect(notice).toContainText('http://localhost:8000/');
  // It is all there is: the rest of the page, unstyled and dead without its script, is hidden.
  await expect(page.getByRole('heading', { name: 'ARCBALL', exact: true })).toBeHidden();
  await expect(page.getByRole('button', { name: 'Copy link' })).toBeHidden();
  // The app itself did not start: no forms.
  await expect(page.getByRole('form')).toHaveCount(0);

  // The browser's own refusals to load the app's module script and stylesheet from file:// (each with its
  // "Failed to load resource") are the situation under test; any other error still fails the test.
  const refusal = /^console error: Access to (script|CSS stylesheet) at 'file:\/\/[^']+' from origin 'null' has been blocked by CORS policy/;
  const refused = consoleProblems.errors.filter((e) => refusal.test(e));
  expect(refused.some((e) => e.includes('Access to script')), 'the module script was refused').toBe(true);
  let failedLoads = refused.length;
  const others = consoleProblems.errors.filter((e) => {
    if (refusal.test(e)) return false;
    if (e === 'console error: Failed to load resource: net::ERR_FAILED' && failedLoads > 0) return !(failedLoads-- > 0);
    return true;
  });
  consoleProblems.errors.splice(0, consoleProblems.errors.length, ...others);
});
