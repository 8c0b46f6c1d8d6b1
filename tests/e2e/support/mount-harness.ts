/**
 * A test bundle's entry (built in memory by mount-and-dispose.spec.ts): one ARCBALL mounted as the page mounts it,
 * with its own stores, and the shared renderer's holder count.
 */

import { mountArcball } from '../../../src/app';
import { createHistory } from '../../../src/history';
import { sharedRendererHolderCount } from '../../../src/scene/sharedRenderer';
import { createConventionsStore, createRotationStore } from '../../../src/store';
import { createExerciseStore } from '../../../src/ui/exercise';
import { createShowStore } from '../../../src/ui/showOptions';

export { sharedRendererHolderCount };

/** Mounts the cube in `viewRoot`, the forms in `panelRoot` and the tools in `toolsRoot`; returns the dispose. */
export function mount(viewRoot: HTMLElement, panelRoot: HTMLElement, toolsRoot: HTMLElement): () => void {
  const rotation = createRotationStore();
  const stores = {
    rotation,
    conventions: createConventionsStore(),
    show: createShowStore(),
    exercise: createExerciseStore(),
    history: createHistory(rotation),
  };
  return mountArcball(stores, { viewRoot, panelRoot, toolsRoot, keyRoot: document });
}
