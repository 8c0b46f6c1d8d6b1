/**
 * The data feature, loaded on first use (see ./entry.ts): the data worker and its client, the Data region's
 * controls (./dataPanel.ts), the timeline under the cube (./timeline.ts) and its plots (./plots.ts), wired together.
 */

import { createDataClient, startDataWorker } from '../../data';
import { connectDataPanel, type LoadedData } from './dataPanel';
import type { DataEntryParts, DataStores } from './entry';
import { connectPlots } from './plots';
import { connectTimeline } from './timeline';

export interface DataFeature {
  /** Reads a file (a drop on the page) as if chosen in data.file. */
  load(file: File): void;
  dispose(): void;
}

export function connectDataFeature(parts: DataEntryParts, stores: DataStores): DataFeature {
  const worker = startDataWorker();
  const client = createDataClient(worker);
  const timeline = connectTimeline(parts.timelineRoot, parts.viewRoot, stores);
  const plots = connectPlots(timeline.plotsRoot, (x) => timeline.seekX(x));
  const unsubscribe = timeline.position.listen((p) => plots.setCursor(p?.x ?? null));

  /** The plots' x: the time, unless it goes back (uPlot needs x in order); then the row number. */
  const xOf = (data: LoadedData, time: Float64Array): { x: Float64Array; xIsTime: boolean } => {
    if (data.message.time !== null && data.timeNote === null) return { x: time, xIsTime: true };
    return { x: Float64Array.from({ length: data.message.summary.rowCount }, (_, r) => r), xIsTime: false };
  };

  const panel = connectDataPanel(parts.root, client, stores.conventions, {
    onLoaded(data) {
      const m = data.message;
      timeline.setSeries(
        m.summary.rowCount === 0
          ? null
          : { rowCount: m.summary.rowCount, time: m.time, quaternions: m.quaternions, timeName: m.timeName ?? 't', timeNote: data.timeNote },
      );
    },
    onPlots(data, loaded) {
      const { x, xIsTime } = xOf(loaded, data.x);
      void plots.setData(data, x, xIsTime).then(() => plots.setCursor(timeline.position.get()?.x ?? null));
    },
  });

  return {
    load: (file) => panel.load(file, file.name),
    dispose() {
      unsubscribe();
      panel.dispose();
      plots.dispose();
      timeline.dispose();
      client.dispose();
      worker.terminate();
    },
  };
}
