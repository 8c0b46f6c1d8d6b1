/**
 * One ARCBALL: the form panel and a cube view with arcball controls, all on one rotation store and one conventions
 * store. Used by the page (src/main.ts) and by each <arcball-viewer> element. The panel is mounted first, so the
 * converter works even where the cube cannot be drawn.
 */

import type { Quat } from './math';
import { connectArcballControls } from './scene/arcballControls';
import { rotationInWords } from './scene/rotationWords';
import { connectView } from './scene/view';
import type { ConventionsStore, RotationStore } from './store';
import type { FormId } from './text/forms';
import { connectAnnouncer, connectRotationAnnouncements } from './ui/announcer';
import { connectCodeExport } from './ui/codeExport';
import { connectPanel } from './ui/panel';

export interface MountOptions {
  /** Where the cube goes; it fills this element. */
  readonly viewRoot: HTMLElement;
  /** Where the forms go; omit for a cube alone. */
  readonly panelRoot?: HTMLElement;
  /** No dragging, no keyboard, no applying. */
  readonly readonly?: boolean;
  /** The forms the panel shows, in order (default: all five). */
  readonly forms?: readonly FormId[];
  /** Forms that fold, for course pages. */
  readonly compact?: boolean;
  /** Where Reset goes (default: the identity). */
  readonly resetRotation?: () => Quat;
}

export function mountArcball(store: RotationStore, conventions: ConventionsStore, options: MountOptions): () => void {
  const readonly = options.readonly ?? false;
  const disposers: (() => void)[] = [];
  // In the view's container: the panel (and anything else mounted in its root) replaces its root's children.
  const announcer = connectAnnouncer(options.viewRoot);
  disposers.push(announcer.dispose);
  const announcements = connectRotationAnnouncements(store, announcer, rotationInWords);
  disposers.push(announcements.dispose);
  if (options.panelRoot) {
    disposers.push(
      connectPanel(options.panelRoot, store, conventions, {
        readonly,
        announce: announcer.announce,
        ...(options.forms ? { forms: options.forms } : {}),
        ...(options.compact ? { compact: true } : {}),
        ...(options.resetRotation ? { resetRotation: options.resetRotation } : {}),
      }),
    );
    if (!options.compact) {
      const codeRoot = document.createElement('div');
      options.panelRoot.append(codeRoot);
      disposers.push(connectCodeExport(codeRoot, store, conventions));
    }
  }
  const view = connectView(options.viewRoot, store, { readonly });
  disposers.push(view.dispose);
  if (!readonly) {
    const controls = connectArcballControls(view.canvas, store, {
      onDragChange: (dragging) => {
        view.setDragOverlay(dragging);
        announcements.setBusy(dragging);
      },
    });
    disposers.push(controls.dispose);
  }
  // Last in, first out; a copy, so disposing twice is harmless and in the same order.
  return () => [...disposers].reverse().forEach((dispose) => dispose());
}
