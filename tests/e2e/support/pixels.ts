/**
 * Reading what a cube canvas actually shows. The views are 2D canvases (the shared WebGL renderer copies its pixels
 * into each), so getImageData on them reads the cube as the user sees it, whatever the page's CSS says.
 */

import type { Locator, Page } from '@playwright/test';

export interface CanvasPixels {
  /** The canvas' drawing buffer size (device pixels). */
  readonly width: number;
  readonly height: number;
  /** Pixels with any opacity, out of width·height. */
  readonly opaque: number;
  /**
   * Pixels in the centre square with a saturated colour: a face of the cube. The square's side is a fifth of the
   * canvas' smaller side; the cube (a unit cube seen with ±1.6 units across the smaller side) covers it at any
   * rotation, since even its inscribed ball projects to a disc of radius 0.156 of that side.
   */
  readonly centreSaturated: number;
  /** Pixels in that centre square. */
  readonly centreTotal: number;
}

/**
 * Runs in the page: counts the canvas' non-transparent pixels and the saturated ones in its centre. Self-contained
 * (it is serialized into the page). A pixel counts as saturated when it is opaque and its channels differ by at
 * least 60 of 255 (the face colours differ by 100 or more; white labels, black edges and grey shading do not).
 */
export function measureCanvas(canvas: HTMLCanvasElement): CanvasPixels {
  const { width, height } = canvas;
  if (width === 0 || height === 0) return { width, height, opaque: 0, centreSaturated: 0, centreTotal: 0 };
  const context = canvas.getContext('2d');
  if (!context) throw new Error('The cube canvas has no 2D context.');
  const data = context.getImageData(0, 0, width, height).data;
  let opaque = 0;
  let centreSaturated = 0;
  let centreTotal = 0;
  const half = Math.max(1, Math.round(Math.min(width, height) * 0.1));
  const x0 = Math.round(width / 2) - half;
  const x1 = Math.round(width / 2) + half;
  const y0 = Math.round(height / 2) - half;
  const y1 = Math.round(height / 2) + half;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = 4 * (y * width + x);
      const r = data[i]!;
      const g = data[i + 1]!;
      const b = data[i + 2]!;
      const a = data[i + 3]!;
      if (a > 0) opaque++;
      if (x >= x0 && x < x1 && y >= y0 && y < y1) {
        centreTotal++;
        if (a === 255 && Math.max(r, g, b) - Math.min(r, g, b) >= 60) centreSaturated++;
      }
    }
  }
  return { width, height, opaque, centreSaturated, centreTotal };
}

/** The pixels of the canvas `canvas` points at (in the page, a frame or a shadow root). */
export async function readCanvasPixels(canvas: Locator): Promise<CanvasPixels> {
  return canvas.evaluate(measureCanvas);
}

/**
 * Why the pixels do not show a cube, or '' when they do: the cube's silhouette (at least a face, 0.098 of the
 * smaller side squared) must be covered, and at least a quarter of the centre square must be in a face colour (the
 * rest is the labels' text, the edges and the axes).
 */
export function cubeProblem(p: CanvasPixels): string {
  if (p.width === 0 || p.height === 0) return `the canvas is ${p.width}×${p.height}`;
  const side = Math.min(p.width, p.height);
  if (p.opaque < 0.07 * side * side) return `only ${p.opaque} of ${p.width}×${p.height} pixels are drawn`;
  if (p.centreSaturated < 0.25 * p.centreTotal) {
    return `only ${p.centreSaturated} of the ${p.centreTotal} centre pixels have a face colour`;
  }
  return '';
}

export function showsCube(p: CanvasPixels): boolean {
  return cubeProblem(p) === '';
}

/** The pixels of every <arcball-viewer> matched by `selector`, read from the canvas in each one's shadow root. */
export async function readViewerPixels(page: Page, selector: string): Promise<(CanvasPixels | null)[]> {
  return page.evaluate(
    ({ selector, measure }) => {
      // eslint-disable-next-line @typescript-eslint/no-implied-eval -- the measuring function, passed as source text
      const fn = new Function(`return (${measure})`)() as (c: HTMLCanvasElement) => unknown;
      return [...document.querySelectorAll(selector)].map((el) => {
        const canvas = el.shadowRoot?.querySelector('canvas');
        return canvas ? fn(canvas) : null;
      });
    },
    { selector, measure: measureCanvas.toString() },
  ) as Promise<(CanvasPixels | null)[]>;
}
