/**
 * Helpers for the teaching tools (issue 10): the page opened on Playwright's clock, paused, so that every animation
 * frame and every timer runs only when a test advances the clock; what the view draws (data-shown-quaternion,
 * data-animating); everything that holds the store's rotation, read in one go; and the tools found by role and name.
 * They work in the app and inside an <arcball-viewer>'s shadow root (Scope).
 */

import type { Locator, Page } from '@playwright/test';
import { cubeView, expect } from './fixtures';
import type { Scope } from './conventions';

/**
 * Installs Playwright's clock, paused, before the page loads, then opens `path` and waits until the cube holds a
 * rotation: every animation frame and timer of the page runs only in page.clock.runFor. Runs 300 ms, so that the first
 * frames have been drawn and the URL (written 250 ms after a change) has settled.
 */
export async function openPaused(page: Page, path: string): Promise<void> {
  await page.clock.install({ time: 0 });
  await page.clock.pauseAt(1000);
  await page.goto(path);
  await expect(cubeView(page)).toHaveAttribute('data-quaternion', /^[^,]+(,[^,]+){3}$/);
  await page.clock.runFor(300);
}

export type Quat = [number, number, number, number];

function parseQuat(text: string | null, what: string): Quat | null {
  if (text === null) return null;
  const values = text.split(',').map(Number);
  if (values.length !== 4 || values.some((v) => !Number.isFinite(v))) throw new Error(`${what} is "${text}", not 4 numbers.`);
  return values as Quat;
}

/** The rotation the view drew in its last frame, when that is not simply the store's (data-shown-quaternion). */
export async function shownQuaternion(view: Locator): Promise<Quat | null> {
  return parseQuat(await view.getAttribute('data-shown-quaternion'), 'data-shown-quaternion');
}

/**
 * Everything that holds the store's rotation, as text, bit for bit: data-quaternion, the five forms' fields, and the
 * URL's fragment.
 */
export interface StoreSnapshot {
  readonly quaternion: string | null;
  readonly fields: Record<string, string>;
  readonly hash: string;
}

export async function storeSnapshot(scope: Scope): Promise<StoreSnapshot> {
  const view = scope.locator('[data-quaternion]').first();
  return view.evaluate((el) => {
    const root = el.getRootNode() as Document | ShadowRoot;
    const fields: Record<string, string> = {};
    for (const input of root.querySelectorAll<HTMLInputElement>('form input[type="text"]')) {
      if (/^(euler|axisAngle|quat|rotvec|matrix)\./.test(input.name)) fields[input.name] = input.value;
    }
    return { quaternion: el.getAttribute('data-quaternion'), fields, hash: location.hash };
  });
}

declare global {
  interface Window {
    /** data-quaternion values taken since watchStoreAttribute (each change of the attribute). */
    __storeChanges?: (string | null)[];
    /** What the view said it drew, at each change of data-shown-quaternion or data-animating. */
    __shown?: { shown: string | null; animating: string | null }[];
  }
}

/** From now on, records every change of the view's data-quaternion (read back with storeChanges). */
export async function watchStoreAttribute(view: Locator): Promise<void> {
  await view.evaluate((el) => {
    const changes: (string | null)[] = [];
    window.__storeChanges = changes;
    new MutationObserver((records) => records.forEach(() => changes.push(el.getAttribute('data-quaternion')))).observe(el, {
      attributes: true,
      attributeFilter: ['data-quaternion'],
    });
  });
}

export async function storeChanges(page: Page): Promise<(string | null)[]> {
  return page.evaluate(() => [...(window.__storeChanges ?? [])]);
}

/** From now on, records what the view says it shows, each time it changes (read back with shownLog). */
export async function watchShown(view: Locator): Promise<void> {
  await view.evaluate((el) => {
    const log: { shown: string | null; animating: string | null }[] = [];
    window.__shown = log;
    new MutationObserver(() =>
      log.push({ shown: el.getAttribute('data-shown-quaternion'), animating: el.getAttribute('data-animating') }),
    ).observe(el, { attributes: true, attributeFilter: ['data-shown-quaternion', 'data-animating'] });
  });
}

export async function shownLog(page: Page): Promise<{ shown: string | null; animating: string | null }[]> {
  return page.evaluate(() => [...(window.__shown ?? [])]);
}

export function button(scope: Scope, name: string): Locator {
  return scope.getByRole('button', { name, exact: true });
}

/** The caption of the Euler steps (role="status" inside the group "Euler steps"). */
export function stepCaption(scope: Scope): Locator {
  return scope.getByRole('group', { name: 'Euler steps', exact: true }).getByRole('status');
}

/** The "Turn by" group. */
export function turnForm(scope: Scope): Locator {
  return scope.getByRole('group', { name: 'Turn by', exact: true });
}

/** A control of the Turn by group by its input name (turn.axis, turn.x, turn.angle, …). */
export function turnInput(scope: Scope, name: string): Locator {
  return turnForm(scope).locator(`[name="${name}"]`);
}

/** The app's link notice for a link whose rotation was read but something else in it was not (role alert). */
export function linkNotice(page: Page): Locator {
  return page.getByRole('alert').filter({ hasText: /The rest of the link was used\.$/ });
}
