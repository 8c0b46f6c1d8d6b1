/**
 * In the browser: draws 1,000,000 rows × 4 curves (a quaternion's components) 600 px wide with each candidate, and
 * times the first drawing (from the data in Float64Arrays to pixels on the canvas) and redraws at other x ranges
 * (zoom and pan). Results go to window.__results for ./run.ts.
 */

import { Chart, LineController, LineElement, LinearScale, PointElement, Decimation } from 'chart.js';
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { decimate } from '../../../../src/ui/data/decimate';

Chart.register(LineController, LineElement, LinearScale, PointElement, Decimation);

const N = Number(new URLSearchParams(location.search).get('rows') ?? 1_000_000);
const WIDTH = 600;
const HEIGHT = 150;
const COLORS = ['#1d2330', '#c62828', '#2e7d32', '#1f5fbf'];

const x = new Float64Array(N);
const curves = [0, 1, 2, 3].map(() => new Float64Array(N));
for (let r = 0; r < N; r++) {
  const t = r / 100;
  x[r] = t;
  curves[0]![r] = Math.cos(t / 2);
  curves[1]![r] = Math.sin(t / 2) * 0.6 + 0.01 * Math.sin(r);
  curves[2]![r] = Math.sin(t / 7) * 0.3;
  curves[3]![r] = Math.sin(t / 2) * 0.8;
}
const X_END = x[N - 1]!;

/** Time until the canvas has been painted: the work itself, then the next frame. */
const nextFrame = () => new Promise<void>((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));

/** The windows redrawn after the first draw: 8 zooms in, then 8 pans at the deepest zoom. */
function windows(): [number, number][] {
  const out: [number, number][] = [];
  for (let k = 1; k <= 8; k++) {
    const span = X_END / 2 ** k;
    out.push([X_END / 2 - span / 2, X_END / 2 + span / 2]);
  }
  const span = X_END / 256;
  for (let k = 0; k < 8; k++) out.push([X_END / 3 + k * span * 0.1, X_END / 3 + k * span * 0.1 + span]);
  return out;
}

interface Candidate {
  readonly name: string;
  create(root: HTMLElement): void;
  setRange(min: number, max: number): void;
  destroy(): void;
}

function uplotAll(): Candidate {
  let plot: uPlot;
  return {
    name: 'uPlot 1.6.32, every row',
    create(root) {
      plot = new uPlot(
        {
          width: WIDTH, height: HEIGHT, legend: { show: false }, cursor: { show: false },
          scales: { x: { time: false }, y: { range: [-1.05, 1.05] } },
          series: [{}, ...COLORS.map((stroke) => ({ stroke, width: 1, points: { show: false } }))],
        },
        [x, ...curves],
        root,
      );
    },
    setRange: (min, max) => plot.setScale('x', { min, max }),
    destroy: () => plot.destroy(),
  };
}

function uplotM4(): Candidate {
  let plot: uPlot;
  let view = { min: 0, max: X_END };
  const draw = () => {
    const d = decimate(x, curves, view.min, view.max, WIDTH);
    plot.setData([d.x, ...d.curves]);
  };
  return {
    name: 'uPlot 1.6.32 + M4 (the app)',
    create(root) {
      view = { min: 0, max: X_END };
      plot = new uPlot(
        {
          width: WIDTH, height: HEIGHT, legend: { show: false }, cursor: { show: false },
          scales: { x: { time: false, range: () => [view.min, view.max] }, y: { range: [-1.05, 1.05] } },
          series: [{}, ...COLORS.map((stroke) => ({ stroke, width: 1, points: { show: false } }))],
        },
        [new Float64Array(0), ...curves.map(() => new Float64Array(0))],
        root,
      );
      draw();
    },
    setRange(min, max) {
      view = { min, max };
      draw();
    },
    destroy: () => plot.destroy(),
  };
}

function chartJs(): Candidate {
  let chart: Chart;
  return {
    name: 'Chart.js 4.6.1, decimation min-max',
    create(root) {
      const canvas = document.createElement('canvas');
      canvas.width = WIDTH;
      canvas.height = HEIGHT;
      root.append(canvas);
      // Chart.js takes points as objects (parsing: false): one object per row and curve.
      const datasets = curves.map((c, i) => ({
        data: Array.from({ length: N }, (_, r) => ({ x: x[r]!, y: c[r]! })),
        borderColor: COLORS[i],
        borderWidth: 1,
        pointRadius: 0,
        indexAxis: 'x' as const,
      }));
      chart = new Chart(canvas, {
        type: 'line',
        data: { datasets },
        options: {
          responsive: false, animation: false, parsing: false, normalized: true, spanGaps: true,
          plugins: { decimation: { enabled: true, algorithm: 'min-max' }, legend: { display: false }, tooltip: { enabled: false } },
          scales: { x: { type: 'linear', min: 0, max: X_END }, y: { min: -1.05, max: 1.05 } },
        },
      });
    },
    setRange(min, max) {
      chart.options.scales['x']!.min = min;
      chart.options.scales['x']!.max = max;
      chart.update('none');
    },
    destroy: () => chart.destroy(),
  };
}

function handCanvas(): Candidate {
  let canvas: HTMLCanvasElement;
  let view = { min: 0, max: X_END };
  const draw = () => {
    const ctx = canvas.getContext('2d')!;
    ctx.clearRect(0, 0, WIDTH, HEIGHT);
    const d = decimate(x, curves, view.min, view.max, WIDTH);
    const sx = WIDTH / (view.max - view.min);
    d.curves.forEach((c, i) => {
      ctx.beginPath();
      ctx.strokeStyle = COLORS[i]!;
      for (let k = 0; k < d.x.length; k++) {
        const px = (d.x[k]! - view.min) * sx;
        const py = HEIGHT / 2 - (c[k]! / 1.05) * (HEIGHT / 2);
        if (k === 0) ctx.moveTo(px, py);
        else ctx.lineTo(px, py);
      }
      ctx.stroke();
    });
  };
  return {
    name: 'hand-written canvas + M4',
    create(root) {
      canvas = document.createElement('canvas');
      canvas.width = WIDTH;
      canvas.height = HEIGHT;
      root.append(canvas);
      view = { min: 0, max: X_END };
      draw();
    },
    setRange(min, max) {
      view = { min, max };
      draw();
    },
    destroy: () => canvas.remove(),
  };
}

const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]!;

async function measure(candidate: Candidate, runs: number) {
  const root = document.getElementById('plot')!;
  const firstMs: number[] = [];
  const firstWorkMs: number[] = [];
  const redrawMs: number[] = [];
  const redrawWorkMs: number[] = [];
  let worstRedrawMs = 0;
  for (let run = 0; run < runs; run++) {
    root.replaceChildren();
    await nextFrame();
    const start = performance.now();
    candidate.create(root);
    firstWorkMs.push(performance.now() - start);
    await nextFrame();
    firstMs.push(performance.now() - start);
    for (const [min, max] of windows()) {
      const t = performance.now();
      candidate.setRange(min, max);
      redrawWorkMs.push(performance.now() - t);
      await nextFrame();
      const ms = performance.now() - t;
      redrawMs.push(ms);
      worstRedrawMs = Math.max(worstRedrawMs, ms);
    }
    candidate.destroy();
  }
  return {
    name: candidate.name,
    firstMs: median(firstMs),
    firstWorkMs: median(firstWorkMs),
    redrawMs: median(redrawMs),
    redrawWorkMs: median(redrawWorkMs),
    worstRedrawMs,
  };
}

declare global {
  interface Window {
    __results?: unknown;
    __error?: string;
  }
}

(async () => {
  const runs = Number(new URLSearchParams(location.search).get('runs') ?? 3);
  const results = [];
  for (const make of [uplotM4, uplotAll, handCanvas, chartJs]) results.push(await measure(make(), runs));
  window.__results = { rows: N, width: WIDTH, runs, results };
})().catch((error: unknown) => {
  window.__error = String(error);
});
