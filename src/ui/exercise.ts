/**
 * Exercises for course pages: a target rotation (the view shows it as a ghost cube), the distance to it, and a
 * "Matched" message within a tolerance. In exercise mode the target's numbers are shown nowhere, so the student must
 * find the rotation; hide= takes forms away, so it must be typed in the ones left. "Make exercise link" writes such
 * a link from the current rotation.
 */

import { IDENTITY_QUAT, quatAngleBetween, type Quat } from '../math';
import { rotationInWords } from '../scene/rotationWords';
import { createStore, type ConventionsStore, type RotationStore, type Store } from '../store';
import type { Conventions } from '../text/conventions';
import { parseFormList, type FormId } from '../text/forms';
import { formatLink } from '../text/link';
import { formatExact, parseNumber } from '../text/numbers';
import { ROTATION_KEYS, readRotationText, writeRotationText } from '../text/rotationText';
import { copyText } from './clipboard';
import { element } from './dom';
import { readLinkParam, type LinkExtension } from './share';

export interface Exercise {
  readonly target?: Quat;
  /** Matched when the geodesic angle to the target is at most this. */
  readonly toleranceDeg: number;
  /** Exercise mode: the target's numbers are not shown. */
  readonly hideNumbers: boolean;
  /** Forms not shown. */
  readonly hiddenForms: readonly FormId[];
}

export const DEFAULT_TOLERANCE_DEG = 2;
export const NO_EXERCISE: Exercise = { toleranceDeg: DEFAULT_TOLERANCE_DEG, hideNumbers: false, hiddenForms: [] };

export function createExerciseStore(initial: Exercise = NO_EXERCISE): Store<Exercise> {
  return createStore(initial);
}

/** Target keys in links: target-q=, target-euler=, … (each read in the link's settings, like the rotation). */
export const TARGET_KEYS: Readonly<Record<string, FormId>> = Object.fromEntries(
  Object.entries(ROTATION_KEYS).map(([key, id]) => [`target-${key}`, id]),
);

/** The tolerance in degrees: a number in (0, 180]. Throws RangeError naming `what`. */
export function parseTolerance(text: string, what: string): number {
  const value = parseNumber(text, what);
  if (!(value > 0 && value <= 180)) throw new RangeError(`${what} must be an angle in degrees above 0 and at most 180, not ${value}.`);
  return value;
}

/**
 * Reads the exercise parameters of a link (or the element's attributes, by the same names), the target's numbers in
 * `conventions` (the link's own settings, or the element's); returns the problems.
 */
export function readExercise(params: ReadonlyMap<string, string>, conventions: Conventions, exercise: Store<Exercise>): string[] {
  const problems: string[] = [];
  let next: Exercise = NO_EXERCISE;
  for (const [key, id] of Object.entries(TARGET_KEYS)) {
    readLinkParam(params, key, (v) => (next = { ...next, target: readRotationText(id, v, conventions, `The target ${key}=`).rotation }), problems);
  }
  readLinkParam(params, 'tol', (v) => (next = { ...next, toleranceDeg: parseTolerance(v, 'The tolerance tol=') }), problems);
  readLinkParam(params, 'hide', (v) => (next = { ...next, hiddenForms: parseFormList(v, 'hide=') }), problems);
  next = { ...next, hideNumbers: params.has('exercise') };
  exercise.set(next);
  return problems;
}

/** An exercise's link parameters (only those that differ from no exercise), the target in `c`'s quaternion order. */
function exerciseParams(e: Exercise, c: Conventions): (readonly [string, string])[] {
  const out: (readonly [string, string])[] = [];
  if (e.target) out.push(['target-q', writeRotationText('quat', e.target, c)]);
  if (e.toleranceDeg !== DEFAULT_TOLERANCE_DEG) out.push(['tol', formatExact(e.toleranceDeg)]);
  if (e.hideNumbers) out.push(['exercise', '']);
  if (e.hiddenForms.length > 0) out.push(['hide', e.hiddenForms.join(',')]);
  return out;
}

export function exerciseLinkExtension(exercise: Store<Exercise>, conventions: ConventionsStore): LinkExtension {
  return {
    keys: [...Object.keys(TARGET_KEYS), 'tol', 'exercise', 'hide'],
    read: (params, linkConventions) => readExercise(params, linkConventions, exercise),
    write: () => exerciseParams(exercise.get(), conventions.get()),
    listen: (listener) => exercise.listen(listener),
  };
}

export interface ExerciseStatusOptions {
  /** Gets data-target-distance (degrees, full precision). */
  readonly viewRoot: HTMLElement;
  /** Called each time the rotation comes within the tolerance (from outside it), with the distance in degrees. */
  readonly onMatch?: (distanceDeg: number) => void;
  readonly announce?: (text: string) => void;
}

/** "Distance to target: 12.3°" and, within the tolerance, "Matched" (role="status"). */
export function connectExerciseStatus(
  root: HTMLElement,
  store: RotationStore,
  exercise: Store<Exercise>,
  { viewRoot, onMatch, announce }: ExerciseStatusOptions,
): () => void {
  const target = element('p', { class: 'exercise-target' });
  const distance = element('p', { class: 'exercise-distance' });
  const matched = element('p', { class: 'exercise-matched', role: 'status' });
  const box = element('section', { class: 'exercise', 'aria-label': 'Exercise' }, target, distance, matched);
  root.replaceChildren(box);
  let wasMatched = false;
  let frame = 0;
  /** The exercise whose target sentence is shown: it changes with the exercise, not with the rotation. */
  let described: Exercise | undefined;
  const refresh = () => {
    frame = 0;
    const e = exercise.get();
    box.hidden = !e.target;
    if (!e.target) {
      delete viewRoot.dataset['targetDistance'];
      wasMatched = false;
      return;
    }
    const degrees = (quatAngleBetween(store.get(), e.target) * 180) / Math.PI;
    viewRoot.dataset['targetDistance'] = formatExact(degrees);
    if (e !== described) {
      described = e;
      target.textContent = e.hideNumbers
        ? 'Turn the cube to match the ghost cube (the target).'
        : `Target (the ghost cube): ${rotationInWords(e.target)}; q = (${e.target.map(formatExact).join(', ')}).`;
    }
    distance.textContent = `Distance to target: ${degrees.toFixed(1)}° (matched within ${formatExact(e.toleranceDeg)}°).`;
    const isMatched = degrees <= e.toleranceDeg;
    matched.textContent = isMatched ? 'Matched: this is the target rotation.' : '';
    if (isMatched && !wasMatched) {
      onMatch?.(degrees);
      announce?.('Matched: this is the target rotation.');
    }
    wasMatched = isMatched;
  };
  const schedule = () => {
    if (frame === 0) frame = requestAnimationFrame(refresh);
  };
  const unsubscribers = [store.listen(schedule), exercise.listen(schedule)];
  refresh();
  return () => {
    unsubscribers.forEach((unsubscribe) => unsubscribe());
    if (frame !== 0) cancelAnimationFrame(frame);
    delete viewRoot.dataset['targetDistance'];
    root.replaceChildren();
  };
}

export interface ExerciseLinkParts {
  readonly make: HTMLButtonElement;
  readonly setStart: HTMLButtonElement;
  readonly status: HTMLElement;
  readonly fallback: HTMLInputElement;
}

/**
 * "Make exercise link": copies a link to this page whose target is the current rotation, whose start is the identity
 * (or the rotation "Set start" kept), in exercise mode, with the current settings.
 */
export function connectExerciseLink(
  parts: ExerciseLinkParts,
  store: RotationStore,
  conventions: ConventionsStore,
  {
    exercise,
    extra = () => [],
  }: {
    /** The exercise now, whose tolerance and hidden forms the new link keeps. */
    readonly exercise?: Store<Exercise>;
    /** Other parameters the link should carry (what is shown). */
    readonly extra?: () => (readonly [string, string])[];
  } = {},
): () => void {
  const controller = new AbortController();
  let start: Quat = IDENTITY_QUAT;
  parts.setStart.addEventListener(
    'click',
    () => {
      start = store.get();
      parts.status.textContent = `Exercises will start from this rotation: ${rotationInWords(start)}.`;
    },
    { signal: controller.signal },
  );
  parts.make.addEventListener(
    'click',
    () => {
      const url = new URL(location.href);
      // The query (?forms=…) stays: the student sees the forms the teacher chose.
      const c = conventions.get();
      const posed: Exercise = { ...(exercise?.get() ?? NO_EXERCISE), target: store.get(), hideNumbers: true };
      url.hash = formatLink(start, c, [...extra(), ...exerciseParams(posed, c)]);
      void copyText(url.href, 'The exercise link', parts, 'Exercise link copied: it asks for this rotation, starting from the start rotation.');
    },
    { signal: controller.signal },
  );
  return () => controller.abort();
}
