/**
 * Watching what the cube view draws while something moves: the rotation drawn in the last frame
 * (data-shown-quaternion), the page's animation frames counted from before the app starts, and Playwright's clock
 * (installed before the page loads, so that the app's frames and timers run only when a test lets time pass).
 */

import type { Locator, Page } from '@playwright/test';
import type { Quat4 } from '../../support/rotation';

declare global {
  interface Window {
    /** rAF callbacks waiting, and animation frames in which any ran. */
    __frames: { pending: number; ran: number; waitTwoFrames(): Promise<void> };
  }
}

/**
 * An init script that counts frames: wraps requestAnimationFrame (whichever is in place: the browser's, or the fake
 * one of page.clock, if the clock was installed first). Counts frames, not callbacks: the view, the panel and an
 * animation may each have one in the same frame (same timestamp).
 */
export function countFrames(): void {
  const request = window.requestAnimationFrame.bind(window);
  const cancel = window.cancelAnimationFrame.bind(window);
  const pending = new Set<number>();
  const frames = {
    get pending() {
      return pending.size;
    },
    ran: 0,
    // Two frames of the page's own clock, not counted: long enough for a loop to have asked for its next frame.
    waitTwoFrames: () => new Promise<void>((resolve) => request(() => request(() => resolve()))),
  };
  window.__frames = frames;
  let lastTime = -1;
  window.requestAnimationFrame = (callback) => {
    const id = request((time) => {
      pending.delete(id);
      if (time !== lastTime) frames.ran++;
      lastTime = time;
      callback(time);
    });
    pending.add(id);
    return id;
  };
  window.cancelAnimationFrame = (id) => {
    pending.delete(id);
    cancel(id);
  };
}

/** The rotation the view drew in its last frame when it is not the store's; undefined when it shows the store's. */
export async function readShownQuaternion(view: Locator): Promise<Quat4 | undefined> {
  const text = await view.getAttribute('data-shown-quaternion');
  if (text === null) return undefined;
  const values = text.split(',').map(Number);
  if (values.length !== 4 || values.some((v) => !Number.isFinite(v))) {
    throw new Error(`data-shown-quaternion is "${text}", not 4 numbers.`);
  }
  return values as unknown as Quat4;
}

/** Axis (unit) and angle (degrees, in [0°, 180°]) of a unit quaternion, by hand: angle = 2·atan2(‖v‖, |w|). */
export function axisAngleOf(q: Quat4): { axis: [number, number, number]; angleDeg: number } {
  const sign = q[0] < 0 ? -1 : 1;
  const norm = Math.hypot(q[1], q[2], q[3]);
  return {
    axis: [(sign * q[1]) / norm, (sign * q[2]) / norm, (sign * q[3]) / norm],
    angleDeg: (2 * Math.atan2(norm, Math.abs(q[0])) * 180) / Math.PI,
  };
}

/** When the page's clock starts (any fixed time will do). */
const START = new Date('2026-01-05T09:00:00Z').getTime();

/**
 * Installs Playwright's clock, paused (Date, timers and requestAnimationFrame are fake, and nothing runs until the
 * test lets time pass), and over its requestAnimationFrame a counter of frames: call before page.goto.
 */
export async function installClockAndFrameCounter(page: Page): Promise<void> {
  await page.clock.install({ time: START });
  await page.clock.pauseAt(START + 1000);
  await page.addInitScript(countFrames);
}

export async function frameCount(page: Page): Promise<{ pending: number; ran: number }> {
  return page.evaluate(() => ({ pending: window.__frames.pending, ran: window.__frames.ran }));
}

/** Lets `ms` of the page's (fake) time pass: its timers and animation frames run, one frame per 16 ms. */
export async function letTimePass(page: Page, ms: number): Promise<void> {
  await page.clock.runFor(ms);
}
