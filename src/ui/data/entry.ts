/**
 * The Data section's door (a disclosure button), in the main bundle: the feature itself (./feature.ts, the worker, uPlot) is imported only
 * when the user opens the section or drops a file on the page, so the page's first load stays small.
 */

import type { History } from '../../history';
import type { ConventionsStore, RotationStore } from '../../store';
import type { DataFeature } from './feature';
import type { RowLink } from './rowLink';

export interface DataEntryParts {
  /** The button that shows and hides `root` (aria-expanded, aria-controls); the feature's controls go into `root`. */
  readonly toggle: HTMLButtonElement;
  readonly root: HTMLElement;
  /** Under the cube: where the timeline and the plots go. */
  readonly timelineRoot: HTMLElement;
  /** The cube's container (it carries data-quaternion; the timeline adds data-row). */
  readonly viewRoot: HTMLElement;
  /** Where a dropped file is taken (the page). */
  readonly dropTarget: Document | HTMLElement;
}

export interface DataStores {
  readonly rotation: RotationStore;
  readonly conventions: ConventionsStore;
  readonly history: History;
  readonly rowLink: RowLink;
}

const hasFiles = (event: DragEvent): boolean => event.dataTransfer?.types.includes('Files') ?? false;

export function connectDataEntry(parts: DataEntryParts, stores: DataStores): () => void {
  const controller = new AbortController();
  const { signal } = controller;
  let feature: Promise<DataFeature> | undefined;
  let disposed = false;

  const open = (): Promise<DataFeature> => {
    feature ??= import('./feature').then(
      ({ connectDataFeature }) => {
        if (disposed) throw new Error('The data section was closed for good before it loaded.');
        return connectDataFeature(parts, stores);
      },
      (error: unknown) => {
        parts.root.textContent = `The data tools could not be loaded (${String(error)}). Reload the page to try again.`;
        throw error;
      },
    );
    return feature;
  };

  const show = (shown: boolean) => {
    parts.toggle.setAttribute('aria-expanded', String(shown));
    parts.root.hidden = !shown;
    if (shown) void open();
  };
  parts.toggle.addEventListener('click', () => show(parts.toggle.getAttribute('aria-expanded') !== 'true'), { signal });

  const target = parts.dropTarget as HTMLElement;
  target.addEventListener('dragover', (event: DragEvent) => {
    if (!hasFiles(event)) return;
    event.preventDefault(); // else the browser opens the file instead of dropping it here
    if (event.dataTransfer) event.dataTransfer.dropEffect = 'copy';
  }, { signal });
  target.addEventListener('drop', (event: DragEvent) => {
    const file = event.dataTransfer?.files[0];
    if (!file) return;
    event.preventDefault();
    show(true);
    void open().then((f) => f.load(file));
  }, { signal });

  return () => {
    disposed = true;
    controller.abort();
    void feature?.then((f) => f.dispose());
  };
}
