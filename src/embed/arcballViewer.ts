/**
 * <arcball-viewer>: the cube (and, with `panel`, the forms) in a shadow root, with its own stores.
 *
 * Rotation attributes, each read in the element's conventions: quaternion="w,x,y,z" (in quaternion-order),
 * euler="a,b,c" (in euler-sequence and units), axis-angle="x,y,z,angle" (angle in units), rotvec="x,y,z" (radians),
 * matrix="r11,…,r33" (row-major, in matrix-meaning). Given together in the page's HTML, the first of quaternion,
 * matrix, axis-angle, rotvec, euler wins, and a notice says so; changed later, the one changed wins.
 * Convention attributes: euler-sequence, quaternion-order, matrix-meaning, units. Layout: panel (the forms and the
 * teaching tools), compact, forms, readonly, show="axis,bodyAxes,gimbal". Exercises: target="w,x,y,z" (in
 * quaternion-order) or target-euler="a,b,c", tol (degrees, default 2), exercise (hide the target's numbers),
 * hide="euler,…" (forms not shown). Reset returns to the rotation the attributes give (the teacher's start).
 * Property: quaternion ([w, x, y, z]; setting normalizes, and a bad value throws RangeError and changes nothing).
 * Events: rotationchange, detail.quaternion = [w, x, y, z], on every change from any source; targetmatch, detail
 * { quaternion, distanceDeg }, each time the rotation comes within the tolerance of the target.
 */

import { mountArcball } from '../app';
import { createHistory, type History } from '../history';
import { IDENTITY_QUAT, parseEulerSequence, type Quat } from '../math';
import { sharedRendererHolderCount } from '../scene/sharedRenderer';
import { createConventionsStore, createRotationStore } from '../store';
import { DEFAULT_CONVENTIONS, type Conventions } from '../text/conventions';
import { parseFormList, type FormId } from '../text/forms';
import { shorten } from '../text/numbers';
import { readRotationText } from '../text/rotationText';
import { createExerciseStore, readExercise } from '../ui/exercise';
import { createShowStore, DEFAULT_SHOW, parseShowList } from '../ui/showOptions';
import styles from '../ui/styles.css?inline';

const ELEMENT_STYLES = `
:host { display: inline-block; position: relative; width: 300px; height: 300px; vertical-align: top; text-align: left;
  box-sizing: border-box; max-width: 100%; }
:host([panel]) { width: 520px; height: auto; }
.viewer { width: 100%; height: 100%; }
.arcball-view { box-sizing: border-box; width: 100%; height: 100%; max-height: none; aspect-ratio: auto; }
:host([panel]) .arcball-view { height: auto; aspect-ratio: 1 / 1; }
:host([panel]) .arcball-panel { margin-top: 0.6rem; }
.attribute-notice { position: absolute; top: 0; left: 0; right: 0; z-index: 2; margin: 0; padding: 4px 8px; font-size: 12px;
  background: #fdecea; color: #b3261e; border-left: 3px solid #b3261e; overflow-wrap: anywhere; }
`;

/** One stylesheet for every element on the page (constructable: allowed under a strict style-src CSP). */
let sheet: CSSStyleSheet | undefined;
function elementSheet(): CSSStyleSheet {
  if (!sheet) {
    sheet = new CSSStyleSheet();
    sheet.replaceSync(styles + ELEMENT_STYLES);
  }
  return sheet;
}

export interface RotationChangeDetail {
  readonly quaternion: [number, number, number, number];
}

export interface TargetMatchDetail {
  readonly quaternion: [number, number, number, number];
  /** The geodesic angle to the target, in degrees. */
  readonly distanceDeg: number;
}

/** Rotation attributes, in the order that decides which wins when the page's HTML gives several. */
const ROTATION_ATTRIBUTES = {
  quaternion: 'quat',
  matrix: 'matrix',
  'axis-angle': 'axisAngle',
  rotvec: 'rotvec',
  euler: 'euler',
} as const satisfies Record<string, FormId>;
type RotationAttribute = keyof typeof ROTATION_ATTRIBUTES;

function oneOf<T extends string>(values: readonly T[]) {
  return (value: string): T => {
    if ((values as readonly string[]).includes(value)) return value as T;
    throw new RangeError(`it must be ${values.map((v) => `"${v}"`).join(' or ')}.`);
  };
}

const CONVENTION_ATTRIBUTES: { readonly [name: string]: { key: keyof Conventions; parse(value: string): string } } = {
  'euler-sequence': { key: 'eulerSequence', parse: parseEulerSequence },
  'quaternion-order': { key: 'quatOrder', parse: oneOf(['wxyz', 'xyzw']) },
  'matrix-meaning': { key: 'matrixMeaning', parse: oneOf(['active', 'passive']) },
  units: { key: 'units', parse: oneOf(['deg', 'rad']) },
};

const LAYOUT_ATTRIBUTES = ['panel', 'readonly', 'compact', 'forms'];
/** Exercise attributes, and the link parameter each stands for (read by the same code as links). */
const EXERCISE_ATTRIBUTES: Readonly<Record<string, string>> = {
  target: 'target-q',
  'target-euler': 'target-euler',
  tol: 'tol',
  exercise: 'exercise',
  hide: 'hide',
};

export class ArcballViewer extends HTMLElement {
  static readonly observedAttributes = [
    ...Object.keys(ROTATION_ATTRIBUTES),
    ...Object.keys(CONVENTION_ATTRIBUTES),
    ...LAYOUT_ATTRIBUTES,
    'show',
    ...Object.keys(EXERCISE_ATTRIBUTES),
  ];

  /** Views on the page holding the shared WebGL renderer (0 when none: the context is released). */
  static get activeViews(): number {
    return sharedRendererHolderCount();
  }

  readonly #store = createRotationStore();
  readonly #conventions = createConventionsStore();
  readonly #show = createShowStore();
  readonly #exercise = createExerciseStore();
  /** Made once the start rotation is set: Undo goes no further back than the rotation the attributes give. */
  #history: History | undefined;
  readonly #viewRoot = document.createElement('div');
  readonly #panelRoot = document.createElement('div');
  readonly #toolsRoot = document.createElement('div');
  readonly #notice = document.createElement('p');
  /** What each attribute said was wrong (shown together). */
  readonly #problems = new Map<string, string>();
  /** Where Reset goes: the rotation the attributes give. */
  #start: Quat = IDENTITY_QUAT;
  #started = false;
  #unmount: (() => void) | undefined;

  constructor() {
    super();
    const shadow = this.attachShadow({ mode: 'open' });
    shadow.adoptedStyleSheets = [elementSheet()];
    const viewer = document.createElement('div');
    viewer.className = 'viewer';
    this.#viewRoot.className = 'arcball-view';
    this.#panelRoot.className = 'arcball-panel';
    this.#toolsRoot.className = 'arcball-tools';
    this.#notice.className = 'attribute-notice';
    this.#notice.setAttribute('role', 'alert');
    this.#notice.hidden = true;
    viewer.append(this.#viewRoot, this.#toolsRoot, this.#panelRoot);
    shadow.append(this.#notice, viewer);
    this.#store.listen((q) => {
      const detail: RotationChangeDetail = { quaternion: [...q] };
      this.dispatchEvent(new CustomEvent('rotationchange', { detail, bubbles: true, composed: true }));
    });
  }

  get quaternion(): [number, number, number, number] {
    return [...this.#store.get()];
  }

  set quaternion(value: readonly number[]) {
    if (!Array.isArray(value) || value.length !== 4) {
      throw new RangeError('arcball-viewer: quaternion must be an array of 4 numbers [w, x, y, z].');
    }
    this.#store.set(value as unknown as Quat);
  }

  connectedCallback(): void {
    if (!this.#started) {
      this.#started = true;
      for (const name of Object.keys(CONVENTION_ATTRIBUTES)) this.#applyConventionAttribute(name);
      this.#applyStartRotation();
      this.#applyShowAttribute();
      this.#applyExerciseAttributes();
      // A page may have set `quaternion` before this script defined the element: that value then shadows the
      // property on the instance. Take it, and set it through the property; a bad one is refused like any other.
      if (Object.hasOwn(this, 'quaternion')) {
        const value = (this as { quaternion: unknown }).quaternion;
        delete (this as { quaternion?: unknown }).quaternion;
        try {
          this.quaternion = value as readonly number[];
        } catch (error) {
          if (!(error instanceof RangeError)) throw error;
          this.#setProblem('quaternion property', `arcball-viewer: the quaternion set before the element was defined was refused: ${error.message}`);
        }
      }
    }
    this.#mount();
  }

  disconnectedCallback(): void {
    this.#unmount?.();
    this.#unmount = undefined;
  }

  attributeChangedCallback(name: string, _old: string | null, value: string | null): void {
    // Before the element is connected, all attributes are read together in connectedCallback.
    if (!this.#started) return;
    if (Object.hasOwn(ROTATION_ATTRIBUTES, name)) {
      this.#problems.delete('rotation attributes');
      if (value !== null) this.#applyRotationAttribute(name as RotationAttribute, value);
    } else if (Object.hasOwn(CONVENTION_ATTRIBUTES, name)) {
      this.#applyConventionAttribute(name);
    } else if (name === 'show') {
      this.#applyShowAttribute();
    } else if (Object.hasOwn(EXERCISE_ATTRIBUTES, name)) {
      this.#applyExerciseAttributes();
      if (name === 'hide' || name === 'exercise') this.#remount();
    } else {
      this.#remount();
    }
  }

  #remount(): void {
    if (this.#unmount) {
      this.#unmount();
      this.#unmount = undefined;
      this.#mount();
    }
  }

  #mount(): void {
    if (this.#unmount) return;
    const panel = this.hasAttribute('panel');
    this.#panelRoot.hidden = !panel;
    let forms: FormId[] | undefined;
    const formsAttribute = this.getAttribute('forms');
    this.#problems.delete('forms');
    if (formsAttribute !== null) {
      try {
        forms = parseFormList(formsAttribute, `arcball-viewer, forms="${shorten(formsAttribute)}"`);
      } catch (error) {
        if (!(error instanceof RangeError)) throw error;
        this.#problems.set('forms', `${error.message} All five are shown.`);
      }
    }
    this.#showProblems();
    this.#toolsRoot.hidden = !panel;
    this.#history ??= createHistory(this.#store); // at the first mount: after the start rotation is set
    this.#unmount = mountArcball(
      { rotation: this.#store, conventions: this.#conventions, show: this.#show, exercise: this.#exercise, history: this.#history },
      {
        viewRoot: this.#viewRoot,
        keyRoot: this.shadowRoot!,
        ...(panel ? { panelRoot: this.#panelRoot, toolsRoot: this.#toolsRoot } : {}),
        readonly: this.hasAttribute('readonly'),
        compact: this.hasAttribute('compact'),
        ...(forms ? { forms } : {}),
        resetRotation: () => this.#start,
        onTargetMatch: (distanceDeg) => {
          const detail: TargetMatchDetail = { quaternion: [...this.#store.get()], distanceDeg };
          this.dispatchEvent(new CustomEvent('targetmatch', { detail, bubbles: true, composed: true }));
        },
      },
    );
  }

  #applyShowAttribute(): void {
    const value = this.getAttribute('show');
    try {
      this.#show.set(value === null ? DEFAULT_SHOW : parseShowList(value, `arcball-viewer, show="${shorten(value)}"`));
      this.#setProblem('show', undefined);
    } catch (error) {
      if (!(error instanceof RangeError)) throw error;
      this.#setProblem('show', error.message);
    }
  }

  /** The exercise attributes, read by the same code as a link's target-…=, tol=, exercise and hide=. */
  #applyExerciseAttributes(): void {
    const params = new Map<string, string>();
    for (const [attribute, key] of Object.entries(EXERCISE_ATTRIBUTES)) {
      const value = this.getAttribute(attribute);
      if (value !== null) params.set(key, value);
    }
    const problems = readExercise(params, this.#conventions.get(), this.#exercise);
    this.#setProblem('exercise', problems.length ? `arcball-viewer: ${problems.join(' ')}` : undefined);
  }

  /** The rotation attributes of the page's HTML: the first given wins; a notice says so when there are several. */
  #applyStartRotation(): void {
    const given = (Object.keys(ROTATION_ATTRIBUTES) as RotationAttribute[]).filter((name) => this.hasAttribute(name));
    const [winner, ...others] = given;
    if (!winner) return;
    this.#applyRotationAttribute(winner, this.getAttribute(winner)!);
    if (others.length > 0) {
      this.#setProblem(
        'rotation attributes',
        `arcball-viewer has ${given.map((n) => `${n}="…"`).join(' and ')}: ${winner} is used and ${others.join(', ')} ignored ` +
          '(quaternion wins over matrix, axis-angle, rotvec and euler). Give one; an attribute changed later wins.',
      );
    }
  }

  /** A bad attribute is shown inside the element (the page's author sees why) and changes nothing. */
  #applyRotationAttribute(name: RotationAttribute, value: string): void {
    try {
      const { rotation } = readRotationText(ROTATION_ATTRIBUTES[name], value, this.#conventions.get(), `The ${name} attribute`);
      this.#store.set(rotation);
      this.#start = this.#store.get();
      // This attribute now gives the rotation: what was said about the others is out of date.
      for (const other of Object.keys(ROTATION_ATTRIBUTES)) this.#problems.delete(other);
      this.#setProblem(name, undefined);
    } catch (error) {
      if (!(error instanceof RangeError)) throw error;
      this.#setProblem(name, `arcball-viewer, ${name}="${shorten(value)}": ${error.message}`);
    }
  }

  #applyConventionAttribute(name: string): void {
    const { key, parse } = CONVENTION_ATTRIBUTES[name]!;
    const value = this.getAttribute(name);
    try {
      const parsed = value === null ? DEFAULT_CONVENTIONS[key] : parse(value);
      this.#conventions.set({ ...this.#conventions.get(), [key]: parsed });
      this.#setProblem(name, undefined);
    } catch (error) {
      if (!(error instanceof RangeError)) throw error;
      this.#setProblem(name, `arcball-viewer, ${name}="${shorten(value ?? '')}": ${error.message}`);
    }
  }

  #setProblem(key: string, message: string | undefined): void {
    if (message === undefined) this.#problems.delete(key);
    else this.#problems.set(key, message);
    this.#showProblems();
  }

  #showProblems(): void {
    this.#notice.textContent = [...this.#problems.values()].join(' ');
    this.#notice.hidden = this.#problems.size === 0;
  }
}

declare global {
  interface HTMLElementTagNameMap {
    'arcball-viewer': ArcballViewer;
  }
  interface HTMLElementEventMap {
    rotationchange: CustomEvent<RotationChangeDetail>;
    targetmatch: CustomEvent<TargetMatchDetail>;
  }
}
