/**
 * The cube canvas as the pointer and the eye see it: where a point of the arcball is on the page (CSS px, as the
 * app maps pointer positions), mouse drags at exact positions, and the canvas's own pixels.
 */

import type { Locator, Page } from '@playwright/test';

export interface CanvasBox {
  readonly left: number;
  readonly top: number;
  readonly width: number;
  readonly height: number;
  /** The centre, CSS px. */
  readonly cx: number;
  readonly cy: number;
  /** R: half the smaller side, CSS px. */
  readonly radius: number;
}

export async function canvasBox(canvas: Locator): Promise<CanvasBox> {
  const { left, top, width, height } = await canvas.evaluate((el) => el.getBoundingClientRect().toJSON() as DOMRect);
  return { left, top, width, height, cx: left + width / 2, cy: top + height / 2, radius: Math.min(width, height) / 2 };
}

export interface PagePoint {
  /** Page position (CSS px) the mouse is sent to. */
  readonly px: number;
  readonly py: number;
  /** The arcball coordinates the app computes from it: x = (px − cx)/R, y = (cy − py)/R. */
  readonly x: number;
  readonly y: number;
}

/**
 * The page position for arcball coordinates (x, y). Chromium reports pointer positions as float32, so the position is
 * rounded to float32 first, and x, y are recomputed from it exactly as the app does: the expected rotation then uses
 * the very numbers the app sees.
 */
export function pointAt(box: CanvasBox, x: number, y: number): PagePoint {
  const px = Math.fround(box.cx + x * box.radius);
  const py = Math.fround(box.cy - y * box.radius);
  return { px, py, x: (px - box.cx) / box.radius, y: (box.cy - py) / box.radius };
}

export interface Drag {
  readonly from: PagePoint;
  readonly to: PagePoint;
  readonly box: CanvasBox;
}

/**
 * Drags on the canvas from arcball coordinates `from` to `to` (x right, y up, in units of R from the centre):
 * presses the left button, moves in `steps` moves, releases (unless `release` is false). The canvas is measured just
 * before, since a click elsewhere may have scrolled the page. Returns the exact points used.
 */
export async function drag(
  page: Page,
  canvas: Locator,
  from: readonly [number, number],
  to: readonly [number, number],
  { steps = 6, release = true }: { steps?: number; release?: boolean } = {},
): Promise<Drag> {
  const box = await canvasBox(canvas);
  const a = pointAt(box, from[0], from[1]);
  const b = pointAt(box, to[0], to[1]);
  await page.mouse.move(a.px, a.py);
  await page.mouse.down();
  await page.mouse.move(b.px, b.py, { steps });
  if (release) await page.mouse.up();
  return { from: a, to: b, box };
}

export interface Rgba {
  readonly r: number;
  readonly g: number;
  readonly b: number;
  readonly a: number;
}

/**
 * The canvas's pixel colour around arcball coordinates (x, y) (x right, y up, in units of R), averaged over a
 * (2·spread + 1)² patch of device pixels.
 */
export async function colourAt(canvas: Locator, x: number, y: number, spread = 2): Promise<Rgba> {
  return canvas.evaluate(
    (el, [x, y, spread]) => {
      const c = el as HTMLCanvasElement;
      const radius = Math.min(c.width, c.height) / 2;
      const px = Math.round(c.width / 2 + x * radius);
      const py = Math.round(c.height / 2 - y * radius);
      const size = 2 * spread + 1;
      const data = c.getContext('2d')!.getImageData(px - spread, py - spread, size, size).data;
      const sum = [0, 0, 0, 0];
      for (let i = 0; i < data.length; i++) sum[i % 4]! += data[i]!;
      const n = size * size;
      return { r: sum[0]! / n, g: sum[1]! / n, b: sum[2]! / n, a: sum[3]! / n };
    },
    [x, y, spread] as const,
  );
}

/** The fraction of the canvas's pixels that are drawn on (alpha > 0); 0 for a blank or zero-size canvas. */
export async function drawnFraction(canvas: Locator): Promise<number> {
  return canvas.evaluate((el) => {
    const c = el as HTMLCanvasElement;
    if (c.width === 0 || c.height === 0) return 0;
    const data = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    let drawn = 0;
    for (let i = 3; i < data.length; i += 4) if (data[i]! > 0) drawn++;
    return drawn / (c.width * c.height);
  });
}

/**
 * The largest alpha on the arcball circle (radius R) at its leftmost point, where neither the cube nor the world axes
 * reach: above 0 only while the circle is drawn.
 */
export async function arcballCircleAlpha(canvas: Locator): Promise<number> {
  return canvas.evaluate((el) => {
    const c = el as HTMLCanvasElement;
    const radius = Math.min(c.width, c.height) / 2;
    const lineWidth = Math.max(1, radius / 150);
    const x = Math.round(c.width / 2 - radius + lineWidth / 2);
    const y = Math.round(c.height / 2);
    const data = c.getContext('2d')!.getImageData(x - 2, y - 2, 5, 5).data;
    let alpha = 0;
    for (let i = 3; i < data.length; i += 4) alpha = Math.max(alpha, data[i]!);
    return alpha;
  });
}
