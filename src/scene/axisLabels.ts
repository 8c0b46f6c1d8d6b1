/**
 * The world axes' letters and the legend (solid: the cube's axes; dashed: the world axes), as HTML over the drawing:
 * text stays sharp and readable at any size, takes the system colours in forced-colors mode, and costs no draw call.
 * The camera never moves, so the world axes always project to the same place: x ends right of the centre and y
 * above it, at WORLD_AXIS_LENGTH / VIEW_HALF_EXTENT of R (half the view's smaller side); z points at the viewer, so
 * its letter (with ⊙, "out of the screen") sits down and left, as z is drawn in textbooks.
 *
 * Nothing here may cover the cube: everything the scene draws of the cube lies within CUBE_REACH·R of the centre.
 */

import { quatToMatrix, type Quat } from '../math';
import { coversCubeAt, projectToView, VIEW_HALF_EXTENT, WORLD_AXIS_LENGTH } from './cubeScene';

/**
 * How far from the centre the cube and its own axes can reach on screen, in units of R: the axes' tips (length 0.95
 * from the centre, seen from 6 units away) project at most 0.633 R out; the cube's bounding sphere to 0.547 R.
 */
export const CUBE_REACH = 0.65;
/** Below this smaller side (CSS px) the legend uses its short words. */
export const SMALL_VIEW_PX = 250;
/** The letters are never smaller than this (CSS px), whatever the view's size. */
export const MIN_LETTER_PX = 12;
const MAX_LETTER_PX = 18;
const GAP_PX = 3;

export interface AxisLabels {
  /** The letters and the legend; decorative (aria-hidden): the view's description says the rotation in words. */
  readonly elements: readonly HTMLElement[];
  /** Lays them out for a view of this size, CSS px. */
  layout(width: number, height: number): void;
  /** Shows the legend's row for the cube's own axes, or hides it while they are not drawn. */
  setBodyAxes(shown: boolean): void;
  /** Where the letters and the legend are (CSS px, roughly: a letter's box), as laid out last. */
  readonly occupied: readonly Box[];
}

/** A box in the view, CSS px from its top left. */
export interface Box {
  readonly left: number;
  readonly top: number;
  readonly width: number;
  readonly height: number;
}

function overlaps(a: Box, b: Box): boolean {
  return a.left < b.left + b.width && b.left < a.left + a.width && a.top < b.top + b.height && b.top < a.top + a.height;
}

/** The letters' font size, CSS px, in a view of this size. */
function letterFontPx(width: number, height: number): number {
  return Math.min(MAX_LETTER_PX, Math.max(MIN_LETTER_PX, (Math.min(width, height) / 2) * 0.06));
}

function span(className: string, text = ''): HTMLSpanElement {
  const el = document.createElement('span');
  el.className = className;
  el.textContent = text;
  return el;
}

export function createAxisLabels(): AxisLabels {
  const x = span('view-axis-label', 'x');
  const y = span('view-axis-label', 'y');
  const z = span('view-axis-label', 'z');
  z.append(span('view-out-of-screen'));
  for (const label of [x, y, z]) label.setAttribute('aria-hidden', 'true');

  const legend = document.createElement('div');
  legend.className = 'view-legend';
  legend.setAttribute('aria-hidden', 'true');
  const solid = document.createElement('span');
  const dashed = document.createElement('span');
  const solidWords = span('view-legend-words');
  const dashedWords = span('view-legend-words');
  // The dashes are spans of their own: a dashed border's pattern depends on its length and looks solid when short.
  const dashes = span('view-legend-dashed');
  dashes.append(span(''), span(''), span(''));
  solid.append(span('view-legend-solid'), solidWords);
  dashed.append(dashes, dashedWords);
  legend.append(solid, dashed);
  let small: boolean | undefined;
  const occupied: Box[] = [];
  const placeLetter = (el: HTMLElement, left: number, top: number, width: number, height: number) => {
    place(el, left, top);
    occupied.push({ left, top, width, height });
  };

  return {
    elements: [x, y, z, legend],
    occupied,
    setBodyAxes(shown) {
      solid.hidden = !shown;
    },
    layout(width, height) {
      const radius = Math.min(width, height) / 2;
      const cx = width / 2;
      const cy = height / 2;
      const font = letterFontPx(width, height);
      const tip = (radius * WORLD_AXIS_LENGTH) / VIEW_HALF_EXTENT;
      // Letter boxes, roughly: a letter is about 0.6 em wide and 1.2 em tall (line box).
      const letterW = 0.6 * font;
      const letterH = 1.2 * font;
      for (const label of [x, y, z]) label.style.fontSize = `${font}px`;
      // x: past the axis' end if it fits, else just above its end.
      occupied.length = 0;
      if (cx + tip + GAP_PX + letterW <= width - GAP_PX) placeLetter(x, cx + tip + GAP_PX, cy - letterH / 2, letterW, letterH);
      else placeLetter(x, cx + tip - letterW, cy - GAP_PX - letterH, letterW, letterH);
      // y: above the axis' end if it fits, else just right of its end.
      if (cy - tip - GAP_PX - letterH >= GAP_PX) placeLetter(y, cx - letterW / 2, cy - tip - GAP_PX - letterH, letterW, letterH);
      else placeLetter(y, cx + GAP_PX, cy - tip, letterW, letterH);
      // z: centred on the diagonal down-left, at the x and y letters' distance.
      const d = (0.85 * radius) / Math.SQRT2;
      const zW = 1.6 * font;
      placeLetter(z, cx - d - zW / 2, cy + d - letterH / 2, zW, letterH);

      const isSmall = Math.min(width, height) < SMALL_VIEW_PX;
      if (isSmall !== small) {
        small = isSmall;
        solidWords.textContent = small ? 'cube' : 'the cube’s axes';
        dashedWords.textContent = small ? 'world' : 'world axes';
        legend.classList.toggle('view-legend-small', small);
      }
      // The legend's size, read once per layout (a size change), with its margin.
      occupied.push({ left: 0, top: 0, width: legend.offsetWidth + 14, height: legend.offsetHeight + 10 });
    },
  };
}

function place(el: HTMLElement, left: number, top: number): void {
  el.style.transform = `translate(${Math.round(left)}px, ${Math.round(top)}px)`;
}

/** Where the cube's own letters sit: this far out along each of its axes (the arrow tips are at 0.95). */
const BODY_LETTER_REACH = 1.1;
/** Darker than the axes' colours, for text on the light view (contrast ≥ 4.5 on white). */
const BODY_LETTER_COLORS = ['#b3261e', '#1d7a2c', '#2450c0'] as const;

export interface BodyAxisLabels {
  readonly elements: readonly HTMLElement[];
  /**
   * Puts x′, y′, z′ beyond the tips of the cube's axes for a cube drawn at `rotation` in a view of this size (CSS px),
   * each only where it covers no part of the cube (as the world letters never do) and none of the `occupied` boxes
   * (the world letters, the legend, what the page puts over the view); all hidden unless `shown`.
   */
  update(rotation: Quat, shown: boolean, width: number, height: number, occupied: readonly Box[]): void;
}

export function createBodyAxisLabels(): BodyAxisLabels {
  const letters = ['x′', 'y′', 'z′'].map((text, i) => {
    const el = span('view-axis-label view-body-label', text);
    el.setAttribute('aria-hidden', 'true');
    el.style.color = BODY_LETTER_COLORS[i]!;
    // A light halo keeps the letter readable over a line or a ring.
    el.style.textShadow = '0 0 2px #ffffff, 0 0 2px #ffffff, 0 0 1px #ffffff';
    el.hidden = true;
    return el;
  });
  /** What each letter shows now ('' hidden), so that an unchanged one is not touched. */
  const shownAs = ['', '', ''];
  return {
    elements: letters,
    update(rotation, shown, width, height, occupied) {
      const font = letterFontPx(width, height);
      const m = shown ? quatToMatrix(rotation) : undefined;
      letters.forEach((el, i) => {
        let style = '';
        if (m) {
          const tip = [m[i]! * BODY_LETTER_REACH, m[3 + i]! * BODY_LETTER_REACH, m[6 + i]! * BODY_LETTER_REACH] as const;
          const [px, py] = projectToView(tip, width, height);
          // The letter's box, roughly (a letter and a prime: about 1 em wide, 1.2 em tall), centred on the point.
          const halfW = 0.5 * font;
          const halfH = 0.6 * font;
          const points = [
            [px, py],
            [px - halfW, py - halfH],
            [px + halfW, py - halfH],
            [px - halfW, py + halfH],
            [px + halfW, py + halfH],
          ] as const;
          const inView = points.every(([x, y]) => x >= 0 && y >= 0 && x <= width && y <= height);
          const box = { left: px - halfW, top: py - halfH, width: 2 * halfW, height: 2 * halfH };
          const clear = inView && !occupied.some((other) => overlaps(box, other));
          if (clear && !points.some(([x, y]) => coversCubeAt(m, x, y, width, height))) {
            style = `${font}|${Math.round(px - halfW)}|${Math.round(py - halfH)}`;
          }
        }
        if (style === shownAs[i]) return;
        shownAs[i] = style;
        el.hidden = style === '';
        if (style === '') return;
        const [size, left, top] = style.split('|');
        el.style.fontSize = `${size}px`;
        place(el, Number(left), Number(top));
      });
    },
  };
}
