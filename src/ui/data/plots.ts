/**
 * The plots under the timeline, drawn by uPlot (a chart library made for large time series; see the README for the
 * measurements behind the choice): the quaternion's components (signs made continuous), the Euler angles in the
 * panel's sequence (unwrapped), the angular speed, all over the same x (the time, or the row). A line marks where the
 * playback is. Pointer: click or drag seeks; the wheel zooms the time axis about the pointer, Shift+drag pans it,
 * a double click shows the whole series; the three plots keep the same range.
 *
 * uPlot's stylesheet is imported here as a file (Vite puts it in the data chunk's CSS): uPlot injects no <style>,
 * so the page keeps working under style-src 'self'.
 */

import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { yieldToEventLoop, type PlotData } from '../../data';
import { eulerAngleNames, eulerAxisNames } from '../../text/eulerForm';
import { element } from '../dom';
import { decimate } from './decimate';
import { magnitudeRange, paddedRange } from './plotRanges';

export interface Plots {
  /** Draws `data` over `x` (the time, or the row numbers when the time cannot be played by). */
  setData(data: PlotData, x: Float64Array, xIsTime: boolean): Promise<void>;
  /** Where the playback is, on x; null hides the line. */
  setCursor(x: number | null): void;
  dispose(): void;
}

/** The components' colours: x red, y green, z blue as the cube's axes; w and the speed in ink. */
const INK = '#1d2330';
const XYZ = ['#c62828', '#2e7d32', '#1f5fbf'] as const;
const PLOT_HEIGHT = 150;


interface Chart {
  readonly plot: uPlot;
  readonly cursor: HTMLElement;
  /** The whole series; the plot gets only what its width shows of the range in view (see ./decimate.ts). */
  readonly x: Float64Array;
  readonly curves: readonly Float64Array[];
}

interface Curve {
  readonly label: string;
  readonly color: string;
  readonly values: Float64Array;
}

export function connectPlots(root: HTMLElement, onSeek: (x: number) => void): Plots {
  const controller = new AbortController();
  const { signal } = controller;
  let charts: Chart[] = [];
  let full: { min: number; max: number } = { min: 0, max: 1 };
  /** The x range in view (every plot's). */
  let view: { min: number; max: number } = { min: 0, max: 1 };
  let cursorX: number | null = null;
  let frameId = 0;
  let generation = 0;

  const width = () => Math.max(200, Math.floor(root.clientWidth || 300));

  const placeCursor = (chart: Chart) => {
    const { plot, cursor } = chart;
    const min = plot.scales['x']?.min;
    const max = plot.scales['x']?.max;
    if (cursorX === null || min === undefined || max === undefined || cursorX < min || cursorX > max) {
      cursor.hidden = true;
      return;
    }
    cursor.hidden = false;
    cursor.style.transform = `translateX(${plot.valToPos(cursorX, 'x')}px)`;
  };

  const setRange = (min: number, max: number) => {
    const span = full.max - full.min;
    let lo = min;
    let hi = max;
    if (hi - lo >= span) {
      lo = full.min;
      hi = full.max;
    } else {
      if (lo < full.min) [lo, hi] = [full.min, full.min + (hi - lo)];
      if (hi > full.max) [lo, hi] = [full.max - (hi - lo), full.max];
    }
    view = { min: lo, max: hi };
    // A burst of wheel or pointer events draws once, in the next frame.
    if (frameId === 0) {
      frameId = requestAnimationFrame(() => {
        frameId = 0;
        for (const chart of charts) render(chart);
      });
    }
  };

  /** Gives the plot the rows its width shows of the range in view, and moves the cursor line. */
  const render = (chart: Chart) => {
    const d = decimate(chart.x, chart.curves, view.min, view.max, chart.plot.over.clientWidth || width());
    chart.plot.setData([d.x, ...d.curves]);
    placeCursor(chart);
  };

  const interact = (chart: Chart) => {
    const over = chart.plot.over;
    const valueAt = (event: PointerEvent | WheelEvent | MouseEvent) => chart.plot.posToVal(event.clientX - over.getBoundingClientRect().left, 'x');
    let drag: { pan: boolean; startPx: number; min: number; max: number } | null = null;
    over.addEventListener('pointerdown', (event) => {
      if (event.button !== 0) return;
      const x = chart.plot.scales['x']!;
      drag = { pan: event.shiftKey, startPx: event.clientX, min: x.min!, max: x.max! };
      over.setPointerCapture(event.pointerId);
      if (!drag.pan) onSeek(valueAt(event));
    }, { signal });
    over.addEventListener('pointermove', (event) => {
      if (!drag) return;
      if (drag.pan) {
        const perPx = (drag.max - drag.min) / Math.max(1, over.clientWidth);
        const shift = (drag.startPx - event.clientX) * perPx;
        setRange(drag.min + shift, drag.max + shift);
      } else {
        onSeek(valueAt(event));
      }
    }, { signal });
    const end = () => (drag = null);
    over.addEventListener('pointerup', end, { signal });
    over.addEventListener('pointercancel', end, { signal });
    over.addEventListener('wheel', (event) => {
      event.preventDefault();
      const x = chart.plot.scales['x']!;
      const at = valueAt(event);
      const factor = event.deltaY < 0 ? 0.8 : 1.25;
      const min = at - (at - x.min!) * factor;
      const max = at + (x.max! - at) * factor;
      // Not closer than a few rows' width.
      if (max - min < (full.max - full.min) * 1e-7) return;
      setRange(min, max);
    }, { signal, passive: false });
    over.addEventListener('dblclick', () => setRange(full.min, full.max), { signal });
  };

  const makeChart = (title: string, curves: readonly Curve[], x: Float64Array, xLabel: string, yLabel: string, yRange: [number, number]): Chart => {
    const figure = element('figure', { class: 'plot' });
    const legend = element(
      'figcaption',
      { class: 'plot-caption' },
      element('span', { class: 'plot-title' }, title),
      ...curves.map((c) => {
        const swatch = element('span', { class: 'plot-swatch' });
        swatch.style.backgroundColor = c.color;
        return element('span', { class: 'plot-key' }, swatch, c.label);
      }),
    );
    const holder = element('div', { class: 'plot-canvas' });
    figure.append(legend, holder);
    root.append(figure);
    const plot = new uPlot(
      {
        width: width(),
        height: PLOT_HEIGHT,
        legend: { show: false },
        cursor: { show: false, drag: { x: false, y: false, setScale: false } },
        // x: the range in view; y: the whole series' range, so it stays put while panning and zooming.
        scales: { x: { time: false, range: () => [view.min, view.max] }, y: { range: () => yRange } },
        series: [{ label: xLabel }, ...curves.map((c) => ({ label: c.label, stroke: c.color, width: 1, spanGaps: false, points: { show: false } }))],
        axes: [
          { label: xLabel, labelSize: 18, size: 36, stroke: INK },
          { label: yLabel, labelSize: 18, size: 56, stroke: INK },
        ],
      },
      [new Float64Array(0), ...curves.map(() => new Float64Array(0))],
      holder,
    );
    const cursor = element('div', { class: 'plot-cursor' });
    cursor.hidden = true;
    plot.over.append(cursor);
    const chart = { plot, cursor, x, curves: curves.map((c) => c.values) };
    interact(chart);
    return chart;
  };

  const clear = () => {
    for (const chart of charts) chart.plot.destroy();
    charts = [];
    root.replaceChildren();
  };

  const observer = new ResizeObserver(() => {
    const w = width();
    for (const chart of charts) {
      if (chart.plot.width === w) continue;
      chart.plot.setSize({ width: w, height: PLOT_HEIGHT });
      render(chart);
    }
  });
  observer.observe(root);

  return {
    async setData(data, x, xIsTime) {
      const mine = ++generation;
      clear();
      if (x.length === 0) return;
      full = { min: x[0]!, max: x[x.length - 1]! };
      if (!(full.max > full.min)) full = { min: full.min - 0.5, max: full.min + 0.5 };
      view = { ...full };
      const unit = data.units === 'deg' ? '°' : 'rad';
      const xLabel = xIsTime ? 'time' : 'row';
      const names = eulerAngleNames(data.sequence);
      const axes = eulerAxisNames(data.sequence);
      const specs: [string, Curve[], string, [number, number]][] = [
        [
          'Quaternion (signs made continuous)',
          ['w', 'x', 'y', 'z'].map((label, i) => ({ label, color: i === 0 ? INK : XYZ[i - 1]!, values: data.quaternion[i]! })),
          'component',
          [-1.05, 1.05],
        ],
        [
          `Euler angles ${data.sequence} (${unit}, unwrapped)`,
          [0, 1, 2].map((i) => ({ label: `${names[i]} about ${axes[i]}`, color: XYZ[i]!, values: data.euler[i]! })),
          unit,
          paddedRange(data.euler),
        ],
        [
          'Angular speed',
          [{ label: `${unit} per ${xIsTime ? 'unit of time' : 'row'}`, color: INK, values: data.speed }],
          `${unit}/${xIsTime ? 's' : 'row'}`,
          magnitudeRange(data.speed),
        ],
      ];
      for (const [title, curves, yLabel, yRange] of specs) {
        // One chart per task; a newer setData (or dispose) stops this one.
        await yieldToEventLoop();
        if (mine !== generation) return;
        const chart = makeChart(title, curves, x, xLabel, yLabel, yRange);
        charts.push(chart);
        // Building the chart and drawing its curves are two tasks.
        await yieldToEventLoop();
        if (mine !== generation) return;
        render(chart);
      }
    },
    setCursor(x) {
      cursorX = x;
      for (const chart of charts) placeCursor(chart);
    },
    dispose() {
      generation++;
      cancelAnimationFrame(frameId);
      observer.disconnect();
      controller.abort();
      clear();
    },
  };
}
