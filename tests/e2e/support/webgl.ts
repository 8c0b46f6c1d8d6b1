/**
 * The page's WebGL contexts, watched from an init script (before the app starts): how many were made and how many are
 * alive, a way to lose and restore the app's own, and a browser without WebGL.
 */

import type { Page } from '@playwright/test';

declare global {
  interface Window {
    /** Every WebGL context the page made, in order. */
    __webglContexts: (WebGLRenderingContext | WebGL2RenderingContext)[];
  }
}

/** From now on, every WebGL context the page makes is recorded in window.__webglContexts. */
export async function recordWebglContexts(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const made: (WebGLRenderingContext | WebGL2RenderingContext)[] = [];
    window.__webglContexts = made;
    const getContext = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, ...args: unknown[]) {
      const context = (getContext as (...a: unknown[]) => unknown).apply(this, args);
      if (/webgl/i.test(String(args[0])) && context && !made.includes(context as WebGL2RenderingContext)) {
        made.push(context as WebGL2RenderingContext);
      }
      return context;
    } as typeof getContext;
  });
}

/** From now on, the page has no WebGL: getContext('webgl2' | 'webgl' | 'experimental-webgl') returns null. */
export async function withoutWebgl(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const getContext = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, ...args: unknown[]) {
      if (['webgl2', 'webgl', 'experimental-webgl'].includes(String(args[0]))) return null;
      return (getContext as (...a: unknown[]) => unknown).apply(this, args);
    } as typeof getContext;
  });
}

export interface ContextCount {
  /** Contexts made so far. */
  readonly made: number;
  /** Of those, the ones not lost. */
  readonly alive: number;
}

export async function countWebglContexts(page: Page): Promise<ContextCount> {
  return page.evaluate(() => ({
    made: window.__webglContexts.length,
    alive: window.__webglContexts.filter((c) => !c.isContextLost()).length,
  }));
}
