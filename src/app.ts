/**
 * One ARCBALL: the form panel, the teaching tools and a cube view with arcball controls, all on one rotation store
 * and the stores beside it (conventions, what is shown, an exercise). Used by the page (src/main.ts) and by each
 * <arcball-viewer> element. The panel is mounted first, so the converter works even where the cube cannot be drawn.
 */

import type { History } from './history';
import type { Quat } from './math';
import { connectArcballControls } from './scene/arcballControls';
import { rotationInWords } from './scene/rotationWords';
import { connectView } from './scene/view';
import { createStore, type ConventionsStore, type RotationStore, type Store } from './store';
import { FORMS, type FormId } from './text/forms';
import { connectAnnouncer, connectRotationAnnouncements } from './ui/announcer';
import { connectCodeExport } from './ui/codeExport';
import type { Exercise } from './ui/exercise';
import { element } from './ui/dom';
import { connectPanel } from './ui/panel';
import type { ShowOptions } from './ui/showOptions';
import { connectTeaching } from './ui/teaching';
import { connectTurnForm } from './ui/turnForm';

export interface MountStores {
  readonly rotation: RotationStore;
  readonly conventions: ConventionsStore;
  readonly show: Store<ShowOptions>;
  readonly exercise: Store<Exercise>;
  /** Undo and redo; kept by the caller so that a remount keeps the steps. */
  readonly history: History;
}

export interface MountOptions {
  /** Where the cube goes; it fills this element. */
  readonly viewRoot: HTMLElement;
  /** Where the forms go; omit for a cube alone. */
  readonly panelRoot?: HTMLElement;
  /** Where the teaching tools go (Undo, Redo, Play, Euler steps, what is shown, the exercise). */
  readonly toolsRoot?: HTMLElement;
  /** Where keyboard shortcuts are heard: the page, or an element's shadow root. */
  readonly keyRoot: Document | ShadowRoot;
  /** No dragging, no keyboard, no applying. */
  readonly readonly?: boolean;
  /** The forms the panel shows, in order (default: all five); an exercise's hidden forms are left out. */
  readonly forms?: readonly FormId[];
  /** Forms that fold, for course pages. */
  readonly compact?: boolean;
  /** Where Reset goes (default: the identity). */
  readonly resetRotation?: () => Quat;
  /** Called each time the rotation comes within an exercise's tolerance of its target. */
  readonly onTargetMatch?: (distanceDeg: number) => void;
}

export function mountArcball(stores: MountStores, options: MountOptions): () => void {
  const { rotation: store, conventions, history } = stores;
  const readonly = options.readonly ?? false;
  const disposers: (() => void)[] = [];
  // In the view's container: the panel (and anything else mounted in its root) replaces its root's children.
  const announcer = connectAnnouncer(options.viewRoot);
  disposers.push(announcer.dispose);
  const announcements = connectRotationAnnouncements(store, announcer, rotationInWords);
  disposers.push(announcements.dispose);
  /** A drag under way (the panel lets forms out of the window wait until it ends). */
  const dragging = createStore(false);
  if (options.panelRoot) {
    const hidden = new Set(stores.exercise.get().hiddenForms);
    // Always in the panel's own order (euler, axisAngle, quat, rotvec, matrix), whatever order they were named in.
    const chosen = new Set(options.forms ?? FORMS.map((f) => f.id));
    const forms = FORMS.map((f) => f.id).filter((id) => chosen.has(id) && !hidden.has(id));
    disposers.push(
      connectPanel(options.panelRoot, store, conventions, {
        readonly,
        announce: announcer.announce,
        forms,
        dragging,
        ...(options.compact ? { compact: true } : {}),
        ...(options.resetRotation ? { resetRotation: options.resetRotation } : {}),
      }),
    );
    const turnRoot = element('div');
    // Folded like the forms in a compact panel: a course page's panel stays short.
    options.panelRoot.append(
      options.compact ? element('details', { class: 'rep-fold' }, element('summary', {}, 'Turn by'), turnRoot) : turnRoot,
    );
    disposers.push(connectTurnForm(turnRoot, store, conventions, { readonly }));
    if (!options.compact && !stores.exercise.get().hideNumbers) {
      const codeRoot = document.createElement('div');
      options.panelRoot.append(codeRoot);
      disposers.push(connectCodeExport(codeRoot, store, conventions, { dragging }));
    }
  }
  const view = connectView(options.viewRoot, store, { readonly, withForms: options.panelRoot !== undefined });
  disposers.push(view.dispose);
  /** A drag, a burst of keys: one undo step, and the rotation said once it ends. */
  const gesture = (active: boolean) => {
    if (active) history.begin();
    else history.end();
    announcements.setBusy(active);
  };
  disposers.push(
    connectTeaching(view, stores, {
      ...(options.toolsRoot ? { toolsRoot: options.toolsRoot } : {}),
      viewRoot: options.viewRoot,
      keyRoot: options.keyRoot,
      readonly,
      announce: announcer.announce,
      ...(options.onTargetMatch ? { onTargetMatch: options.onTargetMatch } : {}),
    }),
  );
  if (!readonly) {
    const controls = connectArcballControls(view.canvas, store, {
      onDragChange: (active) => {
        view.setDragOverlay(active);
        gesture(active);
        dragging.set(active);
      },
      onKeyBurstChange: gesture,
    });
    disposers.push(controls.dispose);
  }
  let disposed = false;
  return () => {
    if (disposed) return;
    disposed = true;
    // Last in, first out.
    [...disposers].reverse().forEach((dispose) => dispose());
  };
}
