/**
 * The cube's surface as the pointer and the eye see it: where a point of the arcball is on the page (CSS px, as the
 * app maps pointer positions), mouse drags at exact positions, and the colours shown at arcball coordinates.
 */

import type { FrameLocator, Locator, Page } from '@playwright/test';
import { isDrawn, luma, picture, pixel, type Picture, type Rgba } from './pixels';

export type { Rgba } from './pixels';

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

/**
 * The cube's surface in `scope` (a page, a frame or an element): the interactive "Cube view" (role application), or
 * the read-only one (role img).
 */
export function cubeSurface(scope: Page | FrameLocator | Locator): Locator {
  return scope
    .getByRole('application', { name: /^Cube view/ })
    .or(scope.getByRole('img', { name: /^Cube view \(read-only\)/ }));
}

/**
 * The colour the view shows around arcball coordinates (x, y) (x right, y up, in units of R), averaged over a
 * (2·spread + 1)² patch of pixels, from a screenshot of the view.
 */
export async function colourAt(view: Locator, x: number, y: number, spread = 2): Promise<Rgba> {
  return colourIn(await picture(view), x, y, spread);
}

/** colourAt, in a picture already taken. */
export function colourIn(p: Picture, x: number, y: number, spread = 2): Rgba {
  const radius = Math.min(p.width, p.height) / 2;
  const px = Math.round(p.width / 2 + x * radius);
  const py = Math.round(p.height / 2 - y * radius);
  const sum = [0, 0, 0, 0];
  for (let dy = -spread; dy <= spread; dy++) {
    for (let dx = -spread; dx <= spread; dx++) {
      const c = pixel(p, px + dx, py + dy);
      sum[0]! += c.r;
      sum[1]! += c.g;
      sum[2]! += c.b;
      sum[3]! += c.a;
    }
  }
  const n = (2 * spread + 1) ** 2;
  return { r: sum[0]! / n, g: sum[1]! / n, b: sum[2]! / n, a: sum[3]! / n };
}

/**
 * Where a world point shows, in arcball coordinates (x right, y up, in units of R from the centre), by hand: the
 * camera is 6 units from the cube's centre on +z, and ±1.6 units at the cube's depth span the view's smaller side.
 */
export function projectToR(p: readonly [number, number, number]): [number, number] {
  const s = 6 / (6 - p[2]) / 1.6;
  return [p[0] * s, p[1] * s];
}

/** colourIn at points around the circle of `radius` (units of R) about the centre, one per degree: [degrees, colour]. */
export function coloursAround(p: Picture, radius: number, spread = 1): [number, Rgba][] {
  const out: [number, Rgba][] = [];
  for (let deg = 0; deg < 360; deg++) {
    const t = (deg * Math.PI) / 180;
    out.push([deg, colourIn(p, radius * Math.cos(t), radius * Math.sin(t), spread)]);
  }
  return out;
}

/** The fraction of the view's pixels that are drawn on (a colour or darker than the background wash). */
export async function drawnFraction(view: Locator): Promise<number> {
  const p = await picture(view);
  let drawn = 0;
  for (let y = 0; y < p.height; y++) for (let x = 0; x < p.width; x++) if (isDrawn(pixel(p, x, y))) drawn++;
  return drawn / (p.width * p.height);
}

/**
 * How much darker (luma, 0 … 255) the view is on the arcball circle (radius R) at its leftmost point than 8 px
 * further in, where neither the cube, the world axes nor the letters reach: above 0 only while the circle is drawn.
 */
export async function arcballCircleContrast(view: Locator): Promise<number> {
  const p = await picture(view);
  const radius = Math.min(p.width, p.height) / 2;
  const lineWidth = Math.max(1, radius / 150);
  const x = Math.round(p.width / 2 - radius + lineWidth / 2);
  const y = Math.round(p.height / 2);
  let darkest = 255;
  for (let dy = -2; dy <= 2; dy++) for (let dx = -2; dx <= 2; dx++) darkest = Math.min(darkest, luma(pixel(p, x + dx, y + dy)));
  return luma(pixel(p, x + 8, y)) - darkest;
}
