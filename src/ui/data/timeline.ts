/**
 * The timeline under the cube: Play and Pause, the row slider (timeline.row, the first row 0), the row and the time
 * shown, the speed (0.25× … 8×) and, without a usable time column, the rate in rows per second. While it is active
 * the rotation store holds the shown row's rotation (so every form shows that row), the cube's container carries
 * data-row, and the link &row=. With a time column, playback follows the time column as seconds and slerps between
 * rows; a whole playback is one undo step, and so is a drag of the slider. Turning the cube any other way (a drag,
 * a form, Undo) leaves the timeline: the row is no longer shown until the next seek or Play.
 */

import type { History } from '../../history';
import type { RotationStore } from '../../store';
import { createStore, type Store } from '../../store';
import { formatDisplay } from '../../text/numbers';
import { element } from '../dom';
import { nearestIndex, positionAtTime, rowRotation, type PlaybackSeries } from './playback';
import type { RowLink } from './rowLink';

export interface TimelineSeries extends PlaybackSeries {
  /** The time column's name, for the time shown ("t" if the file has no header). */
  readonly timeName: string;
  /** Why the time column, though present, is not played by (it goes back), or null. */
  readonly timeNote: string | null;
}

export interface TimelinePosition {
  readonly row: number;
  /** Where the playback is on the plots' x axis: the time (with a time column), else the row. */
  readonly x: number;
}

export interface Timeline {
  /** The data to play, or null (none: the timeline is hidden). Goes to the row a link asked for, else row 0. */
  setSeries(series: TimelineSeries | null): void;
  seekRow(row: number): void;
  /** Seeks to the row whose x (time, or row number) is nearest. */
  seekX(x: number): void;
  /** Where the playback is, for the plots' cursor; null without data. */
  readonly position: Store<TimelinePosition | null>;
  /** Where the plots go (under the controls). */
  readonly plotsRoot: HTMLElement;
  dispose(): void;
}

export interface TimelineStores {
  readonly rotation: RotationStore;
  readonly history: History;
  readonly rowLink: RowLink;
}

export const SPEEDS = [0.25, 0.5, 1, 2, 4, 8] as const;
/** Rows per second without a time column, until the user chooses. */
export const DEFAULT_RATE = 30;

export function connectTimeline(root: HTMLElement, viewRoot: HTMLElement, stores: TimelineStores): Timeline {
  const { rotation, history, rowLink } = stores;
  const controller = new AbortController();
  const { signal } = controller;

  const play = element('button', { type: 'button' }, 'Play');
  const pause = element('button', { type: 'button', class: 'secondary' }, 'Pause');
  const speed = element(
    'select',
    { name: 'timeline.speed' },
    ...SPEEDS.map((s) => element('option', { value: String(s) }, `${s}×`)),
  );
  speed.value = '1';
  const rate = element('input', { type: 'number', name: 'timeline.rate', min: '0.1', max: '100000', step: 'any', inputmode: 'decimal' });
  rate.value = String(DEFAULT_RATE);
  const rateLabel = element('label', { class: 'setting timeline-rate' }, element('span', { class: 'setting-legend' }, 'Rows per second'), rate);
  const slider = element('input', { type: 'range', name: 'timeline.row', min: '0', max: '0', step: '1', value: '0' });
  const rowOut = element('output', { class: 'timeline-row' });
  const timeOut = element('output', { class: 'timeline-time' });
  const timeBox = element('span', {});
  const rowCount = element('span', {});
  const note = element('p', { class: 'note' });
  note.hidden = true;
  const offNote = element('p', { class: 'note timeline-off' }, 'The cube was turned another way, so it shows no row of the data now: seek or press Play to show one again.');
  offNote.hidden = true;
  const plotsRoot = element('div', { class: 'plots-root' });
  const region = element(
    'section',
    { class: 'timeline', 'aria-label': 'Timeline' },
    element('h2', {}, 'Timeline'),
    element('div', { class: 'form-actions timeline-controls' }, play, pause,
      element('label', { class: 'setting timeline-speed' }, element('span', { class: 'setting-legend' }, 'Speed'), speed), rateLabel),
    element('label', { class: 'timeline-slider' }, element('span', { class: 'setting-legend' }, 'Row'), slider),
    element('p', { class: 'timeline-position' }, element('span', {}, 'Row ', rowOut, rowCount), ' ', timeBox),
    note,
    offNote,
    plotsRoot,
  );
  root.replaceChildren(region);
  root.hidden = true;

  const position = createStore<TimelinePosition | null>(null, {
    same: (a, b) => a === b || (a !== null && b !== null && a.row === b.row && a.x === b.x),
  });

  let series: TimelineSeries | null = null;
  /** Play by the time column (it exists and never goes back). */
  let byTime = false;
  let active = false;
  let settingStore = false;
  let playing = false;
  let frameId = 0;
  /** Where the playback was at anchorWallMs: a time (byTime) or a fractional row. */
  let anchorX = 0;
  let anchorWallMs = 0;
  let currentX = 0;
  let sliderSpan = false;

  const rowsPerSecond = (): number => {
    const r = Number(rate.value);
    return Number.isFinite(r) && r > 0 ? r : DEFAULT_RATE;
  };

  const show = (row: number, x: number, q: readonly [number, number, number, number]) => {
    settingStore = true;
    try {
      rotation.set([q[0], q[1], q[2], q[3]]);
    } finally {
      settingStore = false;
    }
    active = true;
    offNote.hidden = true;
    currentX = x;
    if (slider.value !== String(row)) slider.value = String(row);
    rowOut.textContent = String(row);
    const t = series?.time;
    if (t) timeOut.textContent = formatDisplay(byTime ? x : t[row]!);
    slider.setAttribute('aria-valuetext', t ? `row ${row}, ${series!.timeName} = ${timeOut.textContent}` : `row ${row}`);
    viewRoot.dataset['row'] = String(row);
    rowLink.shown.set(row);
    position.set({ row, x: byTime ? x : row });
  };

  const showRow = (row: number) => {
    if (!series) return;
    const r = Math.min(Math.max(0, Math.round(row)), series.rowCount - 1);
    show(r, byTime ? series.time![r]! : r, rowRotation(series, r));
  };

  const showTime = (t: number) => {
    if (!series || !byTime) return;
    const p = positionAtTime(series as TimelineSeries & { time: Float64Array }, t);
    show(p.row, t, p.rotation);
  };

  const endX = (): number => (series ? (byTime ? series.time![series.rowCount - 1]! : series.rowCount - 1) : 0);
  const startX = (): number => (series ? (byTime ? series.time![0]! : 0) : 0);

  const updateButtons = () => {
    play.disabled = playing || !series || series.rowCount < 2;
    pause.disabled = !playing;
  };

  const stop = () => {
    if (!playing) return;
    playing = false;
    cancelAnimationFrame(frameId);
    history.end();
    updateButtons();
  };

  const anchor = () => {
    anchorX = currentX;
    anchorWallMs = performance.now();
  };

  const frame = () => {
    if (!playing || !series) return;
    const elapsed = ((performance.now() - anchorWallMs) / 1000) * Number(speed.value);
    const x = anchorX + (byTime ? elapsed : elapsed * rowsPerSecond());
    const end = endX();
    if (x >= end) {
      if (byTime) showTime(end);
      else showRow(series.rowCount - 1);
      stop();
      return;
    }
    if (byTime) showTime(x);
    else {
      const row = Math.floor(x);
      showRow(row);
      currentX = x; // keep the fraction, so a speed change does not lose it
    }
    frameId = requestAnimationFrame(frame);
  };

  const start = () => {
    if (playing || !series || series.rowCount < 2) return;
    // From the end, a playback starts over.
    if (!active || currentX >= endX()) {
      if (currentX >= endX()) currentX = startX();
      if (byTime) showTime(currentX);
      else showRow(currentX);
    }
    playing = true;
    history.begin();
    anchor();
    updateButtons();
    frameId = requestAnimationFrame(frame);
  };

  play.addEventListener('click', start, { signal });
  pause.addEventListener('click', stop, { signal });
  speed.addEventListener('change', () => playing && anchor(), { signal });
  rate.addEventListener('change', () => playing && anchor(), { signal });

  const endSliderSpan = () => {
    if (!sliderSpan) return;
    sliderSpan = false;
    history.end();
  };
  slider.addEventListener('input', () => {
    if (!sliderSpan) {
      sliderSpan = true;
      history.begin();
    }
    showRow(Number(slider.value));
    if (playing) anchor();
  }, { signal });
  slider.addEventListener('change', endSliderSpan, { signal });
  slider.addEventListener('blur', endSliderSpan, { signal });

  const leave = () => {
    stop();
    active = false;
    delete viewRoot.dataset['row'];
    rowLink.shown.set(null);
    position.set(null);
  };

  const unsubscribers = [
    rotation.listen(() => {
      if (settingStore || !active) return;
      leave();
      offNote.hidden = false;
    }),
    rowLink.requested.listen((row) => {
      if (row === null || !series || row >= series.rowCount) return;
      // After the rest of the link (its rotation) is applied: the row's rotation wins.
      queueMicrotask(() => {
        if (rowLink.requested.get() !== row || !series || row >= series.rowCount) return;
        seekRow(row);
        rowLink.requested.set(null);
      });
    }),
  ];

  function seekRow(row: number): void {
    showRow(row);
    if (playing) anchor();
  }

  function seekX(x: number): void {
    if (!series) return;
    const row = byTime ? nearestIndex(series.time!, x) : Math.round(x);
    // A seek in a playback inside a slerp goes to the row itself.
    showRow(row);
    if (playing) anchor();
  }

  function setSeries(next: TimelineSeries | null): void {
    if (active) leave();
    else stop();
    offNote.hidden = true;
    series = next;
    root.hidden = next === null || next.rowCount === 0;
    if (!next || next.rowCount === 0) {
      updateButtons();
      return;
    }
    byTime = next.time !== null && next.timeNote === null;
    slider.max = String(next.rowCount - 1);
    rowCount.textContent = ` of 0 … ${next.rowCount - 1}`;
    timeBox.replaceChildren(...(next.time ? [`${next.timeName} = `, timeOut] : []));
    rateLabel.hidden = byTime;
    const requested = rowLink.requested.get();
    const row = requested !== null && requested < next.rowCount ? requested : 0;
    const notes = [
      ...(next.timeNote === null ? [] : [next.timeNote]),
      ...(requested !== null && requested >= next.rowCount
        ? [`The link asks for row ${requested}, but the last row is ${next.rowCount - 1}: showing row 0.`]
        : []),
    ];
    note.textContent = notes.join(' ');
    note.hidden = notes.length === 0;
    if (requested !== null) rowLink.requested.set(null);
    currentX = byTime ? next.time![row]! : row;
    showRow(row);
    updateButtons();
  }

  updateButtons();
  return {
    setSeries,
    seekRow,
    seekX,
    position,
    plotsRoot,
    dispose() {
      if (active) leave();
      stop();
      endSliderSpan();
      unsubscribers.forEach((unsubscribe) => unsubscribe());
      controller.abort();
      root.replaceChildren();
      root.hidden = true;
    },
  };
}
