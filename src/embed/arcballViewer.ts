/**
 * <arcball-viewer>: the cube (and, with `panel`, the forms) in a shadow root, with its own store.
 *
 * Attributes: quaternion="w,x,y,z" or euler="phi,theta,psi" (degrees, R = Rz(psi)·Ry(theta)·Rx(phi)); panel; readonly.
 * Property: quaternion ([w, x, y, z]; setting normalizes, and a bad value throws RangeError and changes nothing).
 * Event: rotationchange, detail.quaternion = [w, x, y, z], on every change from any source.
 */

import { mountArcball } from '../app';
import type { Quat } from '../math';
import { sharedRendererHolderCount } from '../scene/sharedRenderer';
import { createRotationStore } from '../store';
import { parseRotation } from '../text/link';
import styles from '../ui/styles.css?inline';

const ELEMENT_STYLES = `
:host { display: inline-block; position: relative; width: 300px; height: 300px; vertical-align: top; text-align: left; }
:host([panel]) { width: 520px; height: auto; }
.viewer { width: 100%; height: 100%; }
.arcball-view { width: 100%; height: 100%; max-height: none; aspect-ratio: auto; }
:host([panel]) .arcball-view { height: auto; aspect-ratio: 1 / 1; }
:host([panel]) .arcball-panel { margin-top: 0.6rem; }
.attribute-notice { position: absolute; top: 0; left: 0; right: 0; z-index: 2; margin: 0; padding: 4px 8px; font-size: 12px;
  background: #fdecea; color: #b3261e; border-left: 3px solid #b3261e; overflow-wrap: anywhere; }
`;

export interface RotationChangeDetail {
  readonly quaternion: [number, number, number, number];
}

export class ArcballViewer extends HTMLElement {
  static readonly observedAttributes = ['quaternion', 'euler', 'panel', 'readonly'];

  /** Views on the page holding the shared WebGL renderer (0 when none: the context is released). */
  static get activeViews(): number {
    return sharedRendererHolderCount();
  }

  readonly #store = createRotationStore();
  readonly #viewRoot = document.createElement('div');
  readonly #panelRoot = document.createElement('div');
  readonly #notice = document.createElement('p');
  #unmount: (() => void) | undefined;

  constructor() {
    super();
    const shadow = this.attachShadow({ mode: 'open' });
    const style = document.createElement('style');
    style.textContent = styles + ELEMENT_STYLES;
    const viewer = document.createElement('div');
    viewer.className = 'viewer';
    this.#viewRoot.className = 'arcball-view';
    this.#panelRoot.className = 'arcball-panel';
    this.#notice.className = 'attribute-notice';
    this.#notice.setAttribute('role', 'alert');
    this.#notice.hidden = true;
    viewer.append(this.#viewRoot, this.#panelRoot);
    shadow.append(style, this.#notice, viewer);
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
    // A page may have set `quaternion` before this script defined the element: that value then shadows the
    // property on the instance. Take it, and set it through the property.
    if (Object.hasOwn(this, 'quaternion')) {
      const value = (this as { quaternion: readonly number[] }).quaternion;
      delete (this as { quaternion?: unknown }).quaternion;
      this.quaternion = value;
    }
    this.#mount();
  }

  disconnectedCallback(): void {
    this.#unmount?.();
    this.#unmount = undefined;
  }

  attributeChangedCallback(name: string, _old: string | null, value: string | null): void {
    if (name === 'quaternion' || name === 'euler') {
      if (value !== null) this.#applyRotationAttribute(name, value);
    } else if (this.#unmount) {
      this.#unmount();
      this.#unmount = undefined;
      this.#mount();
    }
  }

  #mount(): void {
    if (this.#unmount) return;
    const panel = this.hasAttribute('panel');
    this.#panelRoot.hidden = !panel;
    this.#unmount = mountArcball(this.#store, {
      viewRoot: this.#viewRoot,
      ...(panel ? { panelRoot: this.#panelRoot } : {}),
      readonly: this.hasAttribute('readonly'),
    });
  }

  /** A bad attribute is shown inside the element (the page's author sees why) and changes nothing. */
  #applyRotationAttribute(name: 'quaternion' | 'euler', value: string): void {
    try {
      this.#store.set(parseRotation(name === 'quaternion' ? 'quat' : 'euler', value, `The ${name} attribute`));
      this.#notice.hidden = true;
    } catch (error) {
      if (!(error instanceof RangeError)) throw error;
      const shown = value.length > 40 ? `${value.slice(0, 40)}…` : value;
      this.#notice.textContent = `arcball-viewer, ${name}="${shown}": ${error.message}`;
      this.#notice.hidden = false;
    }
  }
}

declare global {
  interface HTMLElementTagNameMap {
    'arcball-viewer': ArcballViewer;
  }
  interface HTMLElementEventMap {
    rotationchange: CustomEvent<RotationChangeDetail>;
  }
}
