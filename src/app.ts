/**
 * One ARCBALL: a cube view with arcball controls and, optionally, the form panel, all on one store.
 * Used by the page (src/main.ts) and by each <arcball-viewer> element.
 */

import { connectArcballControls } from './scene/arcballControls';
import { connectView } from './scene/view';
import type { RotationStore } from './store';
import { connectPanel } from './ui/panel';

export interface MountOptions {
  /** Where the cube goes; it fills this element. */
  readonly viewRoot: HTMLElement;
  /** Where the forms go; omit for a cube alone. */
  readonly panelRoot?: HTMLElement;
  /** No dragging, no keyboard, no applying. */
  readonly readonly?: boolean;
}

export function mountArcball(store: RotationStore, options: MountOptions): () => void {
  const view = connectView(options.viewRoot, store, { readonly: options.readonly ?? false });
  const disposers = [view.dispose];
  if (!options.readonly) {
    disposers.push(connectArcballControls(view.canvas, store, { onDragChange: view.setDragOverlay }));
  }
  if (options.panelRoot) {
    disposers.push(connectPanel(options.panelRoot, store, { readonly: options.readonly ?? false }));
  }
  return () => disposers.reverse().forEach((dispose) => dispose());
}
