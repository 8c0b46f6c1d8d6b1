/**
 * Reading what a cube view shows, as the user sees it: an element screenshot (what the browser composited: the
 * drawing, whether a 2D or a WebGL canvas, with the letters, the legend and the background over and under it),
 * decoded in Node with pngjs. The view's background is a light grey wash (#ffffff … #e9edf5); the cube's faces are
 * saturated colours, its edges dark.
 */

import type { Locator, Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { cubeSurface } from './canvas';

export interface Picture {
  /** CSS px at device scale factor 1 (the tests' setting), so also device pixels. */
  readonly width: number;
  readonly height: number;
  /** RGBA, row by row from the top left. */
  readonly data: Uint8Array;
}

export interface Rgba {
  readonly r: number;
  readonly g: number;
  readonly b: number;
  readonly a: number;
}

/** The element's screenshot, decoded. */
export async function picture(target: Locator): Promise<Picture> {
  const png = PNG.sync.read(await target.screenshot({ animations: 'disabled', caret: 'hide' }));
  return { width: png.width, height: png.height, data: png.data };
}

export function pixel(p: Picture, x: number, y: number): Rgba {
  const i = 4 * (Math.round(y) * p.width + Math.round(x));
  return { r: p.data[i]!, g: p.data[i + 1]!, b: p.data[i + 2]!, a: p.data[i + 3]! };
}

/** max − min of the channels: 0 for greys; the face colours have 100 or more. */
export function saturation(c: Rgba): number {
  return Math.max(c.r, c.g, c.b) - Math.min(c.r, c.g, c.b);
}

/** Rec. 709 luma, 0 … 255. */
export function luma(c: Rgba): number {
  return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

/** Drawn on: a saturated colour or clearly darker than the background wash (whose darkest is #e9edf5, luma 236). */
export function isDrawn(c: Rgba): boolean {
  return saturation(c) >= 30 || luma(c) < 200;
}

/** A face colour: saturated, and neither the labels' white or dark text nor the edges. */
export function isFaceColour(c: Rgba): boolean {
  return saturation(c) >= 60;
}

/** How much `channel` stands out above the larger of the other two (negative: it does not). */
export function lead(c: Rgba, channel: 'r' | 'g' | 'b'): number {
  const others = (['r', 'g', 'b'] as const).filter((k) => k !== channel).map((k) => c[k]);
  return c[channel] - Math.max(...others);
}

/**
 * The violet of the rotation's axis and arc (#7b1fa2, shaded): red and blue well above green, and dark. The −Y face's
 * pink (#d986d9) is as red and blue, but light (luma 160); the blue +Z face has green above red.
 */
export function isViolet(c: Rgba): boolean {
  return c.r - c.g >= 40 && c.b - c.g >= 60 && luma(c) < 110;
}

export interface CanvasPixels {
  readonly width: number;
  readonly height: number;
  /** Pixels drawn on (isDrawn), out of width·height. */
  readonly drawn: number;
  /**
   * Pixels in the centre square in a face colour. The square's side is a fifth of the view's smaller side; the cube
   * (a unit cube seen with ±1.6 units across the smaller side) covers it at any rotation, since even its inscribed
   * ball projects to a disc of radius 0.156 of that side.
   */
  readonly centreFace: number;
  /** Pixels in that centre square. */
  readonly centreTotal: number;
}

export function measurePicture(p: Picture): CanvasPixels {
  const { width, height } = p;
  let drawn = 0;
  let centreFace = 0;
  let centreTotal = 0;
  const half = Math.max(1, Math.round(Math.min(width, height) * 0.1));
  const x0 = Math.round(width / 2) - half;
  const x1 = Math.round(width / 2) + half;
  const y0 = Math.round(height / 2) - half;
  const y1 = Math.round(height / 2) + half;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const c = pixel(p, x, y);
      if (isDrawn(c)) drawn++;
      if (x >= x0 && x < x1 && y >= y0 && y < y1) {
        centreTotal++;
        if (isFaceColour(c)) centreFace++;
      }
    }
  }
  return { width, height, drawn, centreFace, centreTotal };
}

/** What the cube view `view` (the cube's surface, or any element showing exactly the view) shows. */
export async function readCanvasPixels(view: Locator): Promise<CanvasPixels> {
  return measurePicture(await picture(view));
}

/**
 * Why the pixels do not show a cube, or '' when they do: the cube's silhouette (at least a face, 0.098 of the
 * smaller side squared) must be drawn, and at least a quarter of the centre square must be in a face colour (the
 * rest is the labels' text, the edges and the axes).
 */
export function cubeProblem(p: CanvasPixels): string {
  if (p.width === 0 || p.height === 0) return `the view is ${p.width}×${p.height}`;
  const side = Math.min(p.width, p.height);
  if (p.drawn < 0.07 * side * side) return `only ${p.drawn} of ${p.width}×${p.height} pixels are drawn`;
  if (p.centreFace < 0.25 * p.centreTotal) {
    return `only ${p.centreFace} of the ${p.centreTotal} centre pixels have a face colour`;
  }
  return '';
}

export function showsCube(p: CanvasPixels): boolean {
  return cubeProblem(p) === '';
}

/**
 * The pixels of every <arcball-viewer> matched by `selector`, each from its own cube's box in one screenshot of the
 * whole page (one screenshot, not one per element: thirty of those take longer than a poll may wait).
 */
export async function readViewerPixels(page: Page, selector: string): Promise<CanvasPixels[]> {
  const boxes = await cubeSurface(page.locator(selector)).evaluateAll((surfaces) =>
    surfaces.map((el) => {
      const r = el.getBoundingClientRect();
      return { x: r.left + window.scrollX, y: r.top + window.scrollY, width: r.width, height: r.height };
    }),
  );
  const png = PNG.sync.read(await page.screenshot({ fullPage: true, animations: 'disabled', caret: 'hide' }));
  const whole: Picture = { width: png.width, height: png.height, data: png.data };
  return boxes.map((box) => measurePicture(crop(whole, box)));
}

/** The part of `p` in the box (CSS px, rounded in to whole pixels). */
export function crop(p: Picture, box: { x: number; y: number; width: number; height: number }): Picture {
  const x0 = Math.ceil(box.x);
  const y0 = Math.ceil(box.y);
  const width = Math.max(0, Math.min(p.width, Math.floor(box.x + box.width)) - x0);
  const height = Math.max(0, Math.min(p.height, Math.floor(box.y + box.height)) - y0);
  const data = new Uint8Array(4 * width * height);
  for (let y = 0; y < height; y++) {
    const from = 4 * ((y0 + y) * p.width + x0);
    data.set(p.data.subarray(from, from + 4 * width), 4 * y * width);
  }
  return { width, height, data };
}

/** A box in a picture, CSS px from the surface's top left. */
export interface Box {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** The box of `target` relative to the surface's top left, CSS px. */
export async function boxIn(surface: Locator, target: Locator): Promise<Box> {
  const s = (await surface.boundingBox())!;
  const t = (await target.boundingBox())!;
  return { x: t.x - s.x, y: t.y - s.y, width: t.width, height: t.height };
}

/** sRGB relative luminance (WCAG 2). */
export function luminance(c: Rgba): number {
  const lin = (v: number) => ((v /= 255) <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4);
  return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
}

/**
 * Text contrast in a box: the box's corner pixel is the background (glyphs do not reach the corners); the ratio is
 * between it and the pixel inside that differs most from it.
 */
export function contrastIn(p: Picture, box: Box): number {
  const background = luminance(pixel(p, Math.ceil(box.x), Math.ceil(box.y)));
  let best = 1;
  for (let y = Math.ceil(box.y); y < box.y + box.height - 1; y++) {
    for (let x = Math.ceil(box.x); x < box.x + box.width - 1; x++) {
      const l = luminance(pixel(p, x, y));
      best = Math.max(best, (Math.max(l, background) + 0.05) / (Math.min(l, background) + 0.05));
    }
  }
  return best;
}
