/**
 * `npm run bench:ui`: the app's cost per frame against a bare three.js cube page, in headless Chromium (software
 * WebGL, SwiftShader), side by side in one run. Started by ./bench.mjs. Options: --moves N (pointer moves per drag
 * round, 40), --rounds N (timed drag rounds per page, 9), --loads N (timed loads per page, 5), --no-embed,
 * --profile (a CPU profile of one drag round per page: the functions with the most self time), --ref REF (build the
 * app from that commit instead of the working tree), --fragment F (the app's pages open at #F, e.g.
 * --fragment 'euler=30,20,10&show=axis,bodyAxes,gimbal&target-q=0.9,0.3,0.2,0.1' for every overlay shown).
 *
 * Pages: bare (./bare, its canvas the size of the app's cube canvas), app (index.html, cube and panel), and
 * app ?embed (the cube alone, in a viewport the size of the app's cube canvas, so it draws the same pixels).
 * All are built fresh into a temporary folder and served by a plain static server; each is measured in its own
 * browser context. Measurements of the pages are interleaved, and the page that goes first rotates, so the noise
 * of this shared machine falls on all of them alike; every figure is a median.
 *
 * per move: main-thread time per pointer move. Per round, on a page loaded and warmed up by one untimed drag: press
 *   the button at the left of the cube, wait 2 frames, read CDP Performance.getMetrics, then N single mouse moves
 *   (forth to the right of the cube and back), each followed by waiting for the page's next requestAnimationFrame
 *   callback, wait 2 frames, read the metrics again: (ΔTaskDuration)/N. TaskDuration is the renderer main thread's
 *   task time in wall-clock time (Performance.enable timeDomain "timeTicks"), so a task blocked on the GPU process
 *   (a readback) counts in full; a second CDP session with timeDomain "threadTicks" gives the thread's CPU time of
 *   the same tasks, and the difference is time the thread was blocked or descheduled. Script, layout and style are
 *   ScriptDuration, LayoutDuration and RecalcStyleDuration of the timeTicks session. The harness's own share (its
 *   Runtime.evaluate per move and the frames it waits for) is measured the same way with the button held and no
 *   move ("floor", in every fourth round), and shown; the ratio is of the raw figures. One more round per page runs
 *   under a Chromium trace (./trace.ts): the main thread's time in GLES2::ReadPixels per move, and the part of it in
 *   the compositor's Commit.
 * first frame: a new browser context per load (empty HTTP cache; the GPU process and its shader cache are shared,
 *   and one untimed load of each page comes first). ./instrument.ts wraps the WebGL draw calls: the first frame is
 *   performance.now() (ms since navigation start) in the first requestAnimationFrame callback after the first draw
 *   call. Median of the loads. Beside it: the first draw call, and how many shader programs were linked by the first
 *   frame (with SwiftShader the first frame waits, in the compositor's readback, for each one's compile).
 * draw calls: per rendered frame during the timed drags (instrument.ts), median; and in the first frame.
 * gzip JS: every response of resource type "script" of one load, each body gzipped (zlib level 9), summed; 1 KB =
 *   1024 bytes.
 * readbacks: copies of WebGL pixels the page itself makes per rendered frame (instrument.ts): readPixels, and
 *   drawImage or createImageBitmap of a WebGL canvas. The browser's own (software compositing) are not counted.
 * console: warnings and errors of all loads and of the drag rounds, and in how many loads Chromium's "GPU stall due
 *   to ReadPixels" appeared (it reports that once per WebGL context, so it cannot be counted per frame).
 */

import { mkdtempSync, rmSync } from 'node:fs';
import { availableParallelism, loadavg, tmpdir } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { chromium, devices, type Browser, type BrowserContext, type CDPSession, type Page } from '@playwright/test';
import config from '../../../playwright.config';
import { buildApp, buildBare } from './build';
import { instrumentDrawCalls, type FrameRecord } from './instrument';
import { serveFolders } from './serve';
import { startReadbackTrace, type ReadbackTrace } from './trace';

interface Options {
  moves: number;
  rounds: number;
  loads: number;
  embed: boolean;
  profile: boolean;
  ref: string | undefined;
  fragment: string | undefined;
}

function parseOptions(argv: readonly string[]): Options {
  const options: Options = { moves: 40, rounds: 9, loads: 5, embed: true, profile: false, ref: undefined, fragment: undefined };
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i]!;
    const count = (name: 'moves' | 'rounds' | 'loads') => {
      const value = Number(argv[++i]);
      if (!Number.isInteger(value) || value < 1) throw new Error(`${arg} needs a whole number ≥ 1, got ${argv[i]}.`);
      options[name] = name === 'moves' ? value + (value % 2) : value; // even: half forth, half back
    };
    if (arg === '--moves') count('moves');
    else if (arg === '--rounds') count('rounds');
    else if (arg === '--loads') count('loads');
    else if (arg === '--no-embed') options.embed = false;
    else if (arg === '--profile') options.profile = true;
    else if (arg === '--ref' && argv[i + 1]) options.ref = argv[++i];
    else if (arg === '--fragment' && argv[i + 1]) options.fragment = argv[++i]!.replace(/^#/, '');
    else {
      throw new Error(`Unknown option ${arg}. Options: --moves N, --rounds N, --loads N, --no-embed, --profile, --ref REF, --fragment F.`);
    }
  }
  return options;
}

// ---- statistics

function quantile(values: readonly number[], q: number): number {
  if (values.length === 0) return NaN;
  const sorted = [...values].sort((a, b) => a - b);
  const pos = (sorted.length - 1) * q;
  const lo = Math.floor(pos);
  const hi = Math.ceil(pos);
  return sorted[lo]! + (sorted[hi]! - sorted[lo]!) * (pos - lo);
}
const median = (values: readonly number[]) => quantile(values, 0.5);

// ---- pages

interface PageKind {
  readonly name: string;
  readonly url: string;
  readonly viewport: { width: number; height: number };
}

interface ConsoleCounts {
  warnings: number;
  errors: number;
  readPixels: number;
  samples: Set<string>;
}
const noConsole = (): ConsoleCounts => ({ warnings: 0, errors: 0, readPixels: 0, samples: new Set() });

/** The element that takes the drag: by its accessible name, which the app keeps ("Cube view…") whatever its role. */
const CUBE = (page: Page) => page.locator('[aria-label^="Cube view"]').first();

async function openPage(
  browser: Browser,
  kind: PageKind,
  counts: ConsoleCounts,
): Promise<{ context: BrowserContext; page: Page }> {
  const context = await browser.newContext({ ...devices['Desktop Chrome'], viewport: kind.viewport });
  await context.addInitScript(instrumentDrawCalls);
  const page = await context.newPage();
  page.on('console', (message) => {
    const type = message.type();
    if (type !== 'warning' && type !== 'error') return;
    const text = message.text();
    if (type === 'warning') counts.warnings++;
    else counts.errors++;
    if (/ReadPixels/i.test(text)) counts.readPixels++;
    if (counts.samples.size < 4) counts.samples.add(`${type}: ${text.slice(0, 140)}`);
  });
  page.on('pageerror', (error) => {
    counts.errors++;
    if (counts.samples.size < 4) counts.samples.add(`page error: ${error.message.slice(0, 140)}`);
  });
  return { context, page };
}

/** Waits until the page has drawn and shown its first frame; throws, saying so, if it does not within 30 s. */
async function firstFrame(page: Page, kind: PageKind): Promise<void> {
  try {
    await page.waitForFunction(() => window.__uiBench.firstFrameMs >= 0 && window.__uiBench.frames.length > 0, null, {
      timeout: 30_000,
    });
  } catch (error) {
    const draws = await page.evaluate(() => window.__uiBench?.draws ?? 'no instrumentation');
    throw new Error(`${kind.name} (${kind.url}) showed no first frame within 30 s (draw calls seen: ${draws}).`, {
      cause: error,
    });
  }
}

interface Load {
  firstDrawMs: number;
  firstFrameMs: number;
  firstFrameDraws: number;
  programsByFirstFrame: number;
  /** Summed over the page's script responses. */
  jsBytes: number;
  jsGzipBytes: number;
  scripts: string[];
}

async function loadOnce(browser: Browser, kind: PageKind, counts: ConsoleCounts): Promise<Load> {
  const { context, page } = await openPage(browser, kind, counts);
  try {
    const scripts: Promise<{ url: string; body: Buffer }>[] = [];
    page.on('response', (response) => {
      if (response.request().resourceType() === 'script') {
        scripts.push(response.body().then((body) => ({ url: response.url(), body })));
      }
    });
    await page.goto(kind.url);
    await firstFrame(page, kind);
    const state = await page.evaluate(() => ({
      firstDrawMs: window.__uiBench.firstDrawMs,
      firstFrameMs: window.__uiBench.firstFrameMs,
      firstFrameDraws: window.__uiBench.frames[0]!.draws,
      programsByFirstFrame: window.__uiBench.programsByFirstFrame,
    }));
    const bodies = await Promise.all(scripts);
    if (bodies.length === 0) throw new Error(`${kind.name}: the page loaded no script.`);
    return {
      ...state,
      jsBytes: bodies.reduce((sum, s) => sum + s.body.length, 0),
      jsGzipBytes: bodies.reduce((sum, s) => sum + gzipSync(s.body, { level: 9 }).length, 0),
      scripts: bodies.map((s) => new URL(s.url).pathname),
    };
  } finally {
    await context.close();
  }
}

/** A page kept open for the drag rounds, with two CDP sessions reading the metrics in both time domains. */
interface LivePage {
  readonly kind: PageKind;
  readonly page: Page;
  readonly context: BrowserContext;
  readonly wall: CDPSession;
  readonly cpu: CDPSession;
  readonly counts: ConsoleCounts;
  readonly box: { cx: number; cy: number; radius: number; width: number; height: number };
}

async function openLive(browser: Browser, kind: PageKind): Promise<LivePage> {
  const counts = noConsole();
  const { context, page } = await openPage(browser, kind, counts);
  await page.goto(kind.url);
  await firstFrame(page, kind);
  const wall = await context.newCDPSession(page);
  await wall.send('Performance.enable', { timeDomain: 'timeTicks' });
  const cpu = await context.newCDPSession(page);
  await cpu.send('Performance.enable', { timeDomain: 'threadTicks' });
  const rect = await CUBE(page).evaluate((el) => el.getBoundingClientRect().toJSON() as DOMRect);
  const box = {
    cx: rect.left + rect.width / 2,
    cy: rect.top + rect.height / 2,
    radius: Math.min(rect.width, rect.height) / 2,
    width: rect.width,
    height: rect.height,
  };
  return { kind, page, context, wall, cpu, counts, box };
}

type Metrics = Record<string, number>;

async function readMetrics(session: CDPSession): Promise<Metrics> {
  const { metrics } = await session.send('Performance.getMetrics');
  return Object.fromEntries(metrics.map((m) => [m.name, m.value]));
}

interface Round {
  /** ms per move. */
  task: number;
  cpu: number;
  script: number;
  layout: number;
  style: number;
  /** ms of wall clock per move, as the harness saw it. */
  wall: number;
  /** What each rendered frame did. */
  frames: FrameRecord[];
}

interface RoundOptions {
  /** false: the same waits, button held, no moves (the harness's own share). */
  moving?: boolean;
  /** Called just before the first move and just after the last move's frames. */
  bracket?: { start(): Promise<void>; stop(): Promise<void> };
}

/** One drag across the cube with `moves` moves: forth, to the right of the cube, and back. */
async function dragRound(live: LivePage, moves: number, { moving = true, bracket }: RoundOptions = {}): Promise<Round> {
  const { page, box } = live;
  const from = { x: box.cx - 0.6 * box.radius, y: box.cy + 0.15 * box.radius };
  const to = { x: box.cx + 0.6 * box.radius, y: box.cy - 0.15 * box.radius };
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.evaluate(() => window.__uiBench.waitFrames(2));
  await page.evaluate(() => void (window.__uiBench.frames.length = 0));
  await bracket?.start();
  const [wall0, cpu0] = await Promise.all([readMetrics(live.wall), readMetrics(live.cpu)]);
  const start = performance.now();
  const half = moves / 2;
  for (let i = 1; i <= moves; i++) {
    const t = (i <= half ? i : moves - i) / half; // 0 → 1 → 0
    if (moving) await page.mouse.move(from.x + (to.x - from.x) * t, from.y + (to.y - from.y) * t);
    await page.evaluate(() => window.__uiBench.waitFrames(1));
  }
  await page.evaluate(() => window.__uiBench.waitFrames(2));
  const [wall1, cpu1] = await Promise.all([readMetrics(live.wall), readMetrics(live.cpu)]);
  const elapsed = performance.now() - start;
  await bracket?.stop();
  const frames = await page.evaluate(() => [...window.__uiBench.frames]);
  await page.mouse.up();
  await page.evaluate(() => window.__uiBench.waitFrames(2));
  const per = (m0: Metrics, m1: Metrics, name: string) => ((m1[name]! - m0[name]!) * 1000) / moves;
  return {
    task: per(wall0, wall1, 'TaskDuration'),
    cpu: per(cpu0, cpu1, 'TaskDuration'),
    script: per(wall0, wall1, 'ScriptDuration'),
    layout: per(wall0, wall1, 'LayoutDuration'),
    style: per(wall0, wall1, 'RecalcStyleDuration'),
    wall: elapsed / moves,
    frames,
  };
}

interface ProfileNode {
  id: number;
  callFrame: { functionName: string; url: string; lineNumber: number; columnNumber: number };
  hitCount?: number;
  children?: number[];
}

/** Self time of a sampled CPU profile of one drag round, by function, largest first. */
async function profileRound(live: LivePage, moves: number): Promise<string[]> {
  const session = await live.context.newCDPSession(live.page);
  await session.send('Profiler.enable');
  await session.send('Profiler.setSamplingInterval', { interval: 200 });
  let profile: { nodes: unknown[]; samples?: number[]; timeDeltas?: number[] } | undefined;
  await dragRound(live, moves, {
    bracket: {
      start: async () => void (await session.send('Profiler.start')),
      stop: async () => void ({ profile } = await session.send('Profiler.stop')),
    },
  });
  if (!profile) throw new Error('The CPU profile did not stop.');
  await session.detach();
  const nodes = profile.nodes as ProfileNode[];
  const byId = new Map(nodes.map((n) => [n.id, n]));
  const selfUs = new Map<string, number>();
  const samples = profile.samples ?? [];
  const deltas = profile.timeDeltas ?? [];
  let total = 0;
  samples.forEach((id, i) => {
    const node = byId.get(id);
    if (!node) return;
    const { functionName, url, lineNumber, columnNumber } = node.callFrame;
    const key = url
      ? `${functionName || '(anonymous)'} ${url.split('/').pop()}:${lineNumber + 1}:${columnNumber + 1}`
      : functionName || '(native, unnamed)';
    const dt = deltas[i + 1] ?? 0;
    total += dt;
    selfUs.set(key, (selfUs.get(key) ?? 0) + dt);
  });
  const idle = selfUs.get('(idle)') ?? 0;
  return [...selfUs]
    .filter(([key]) => key !== '(idle)')
    .sort((a, b) => b[1] - a[1])
    .slice(0, 14)
    .map(([key, us]) => `${(us / 1000 / moves).toFixed(2).padStart(6)} ms/move  ${((100 * us) / (total - idle)).toFixed(0).padStart(3)}%  ${key}`);
}

// ---- the run

const fmt = (x: number, digits = 1) => (Number.isFinite(x) ? x.toFixed(digits) : '—');
const ratio = (a: number, b: number) => `${fmt(a / b, 2)}×`;

/** Runs `f` for each kind, the first one rotating from call to call. */
async function interleaved<T>(kinds: readonly PageKind[], turn: number, f: (kind: PageKind) => Promise<T>): Promise<Map<string, T>> {
  const results = new Map<string, T>();
  for (let i = 0; i < kinds.length; i++) {
    const kind = kinds[(turn + i) % kinds.length]!;
    results.set(kind.name, await f(kind));
  }
  return results;
}

export async function main(argv: readonly string[]): Promise<void> {
  const options = parseOptions(argv);
  const startedAt = performance.now();
  const work = mkdtempSync(join(tmpdir(), 'arcball-bench-ui-'));
  const log = (line: string) => console.log(`[${((performance.now() - startedAt) / 1000).toFixed(0).padStart(3)} s] ${line}`);
  let browser: Browser | undefined;
  let server: Awaited<ReturnType<typeof serveFolders>> | undefined;
  try {
    log(`building the app (npm run build:app${options.ref ? ` of ${options.ref}` : ', working tree'}) and the bare page ...`);
    const appDir = join(work, 'app');
    const bareDir = join(work, 'bare');
    await Promise.all([buildApp(appDir, { ...(options.ref ? { ref: options.ref } : {}), scratch: work }), buildBare(bareDir)]);
    server = await serveFolders({ '/app/': appDir, '/bare/': bareDir });
    const launchOptions = config.use?.launchOptions ?? {};
    browser = await chromium.launch({ ...launchOptions, headless: true });
    log(`Chromium ${browser.version()}${launchOptions.executablePath ? ` (${launchOptions.executablePath})` : ''}`);

    // The app's cube canvas decides the size the bare page and ?embed draw at.
    const desktop = devices['Desktop Chrome'].viewport;
    const hash = options.fragment ? `#${options.fragment}` : '';
    const appKind: PageKind = { name: 'app', url: `${server.origin}app/index.html${hash}`, viewport: desktop };
    const probe = await openLive(browser, appKind);
    const { width, height } = probe.box;
    await probe.context.close();
    const cubeViewport = { width: Math.round(width), height: Math.round(height) };
    log(`app cube view: ${fmt(width)} × ${fmt(height)} CSS px in a ${desktop.width} × ${desktop.height} viewport`);
    if (hash) log(`the app's pages open at ${hash}`);
    const kinds: PageKind[] = [
      { name: 'bare', url: `${server.origin}bare/?width=${width}&height=${height}`, viewport: desktop },
      appKind,
      ...(options.embed
        ? [{ name: 'app ?embed', url: `${server.origin}app/index.html?embed${hash}`, viewport: cubeViewport }]
        : []),
    ];

    // First frame.
    const loadConsole = new Map(kinds.map((k) => [k.name, noConsole()]));
    const stalledLoads = new Map(kinds.map((k) => [k.name, 0]));
    const load = async (kind: PageKind) => {
      const counts = loadConsole.get(kind.name)!;
      const before = counts.readPixels;
      const result = await loadOnce(browser!, kind, counts);
      if (counts.readPixels > before) stalledLoads.set(kind.name, stalledLoads.get(kind.name)! + 1);
      return result;
    };
    const loads = new Map<string, Load[]>(kinds.map((k) => [k.name, []]));
    const untimed = await interleaved(kinds, 0, load);
    for (let i = 0; i < options.loads; i++) {
      const results = await interleaved(kinds, i, load);
      for (const [name, result] of results) loads.get(name)!.push(result);
    }
    log(`first frame: ${options.loads} timed loads of each page (and 1 untimed)`);

    // Per move.
    const lives: LivePage[] = [];
    for (const kind of kinds) lives.push(await openLive(browser, kind));
    for (const live of lives) await dragRound(live, options.moves); // warm-up
    for (const live of lives) live.counts.warnings = live.counts.errors = live.counts.readPixels = 0;
    const rounds = new Map<string, Round[]>(kinds.map((k) => [k.name, []]));
    const floors = new Map<string, Round[]>(kinds.map((k) => [k.name, []]));
    for (let i = 0; i < options.rounds; i++) {
      for (let j = 0; j < lives.length; j++) {
        const live = lives[(i + j) % lives.length]!;
        rounds.get(live.kind.name)!.push(await dragRound(live, options.moves));
      }
      if (i % 4 === 0) {
        for (const live of lives) floors.get(live.kind.name)!.push(await dragRound(live, options.moves, { moving: false }));
      }
    }
    log(`per move: ${options.rounds} timed drag rounds of ${options.moves} moves on each page (and 1 untimed)`);

    const readbacks = new Map<string, ReadbackTrace>();
    for (const live of lives) {
      let trace: { stop(): Promise<ReadbackTrace> } | undefined;
      await dragRound(live, options.moves, {
        bracket: {
          start: async () => void (trace = await startReadbackTrace(browser!, live.page)),
          stop: async () => void readbacks.set(live.kind.name, await trace!.stop()),
        },
      });
    }
    log('traced one drag round per page');

    const profiles = new Map<string, string[]>();
    if (options.profile) {
      for (const live of lives) profiles.set(live.kind.name, await profileRound(live, options.moves));
      log('profiled one drag round per page');
    }

    // The table.
    const names = kinds.map((k) => k.name);
    const col = (s: string, w = 12) => s.padStart(w);
    const of = <T>(map: Map<string, T[]>, name: string, f: (t: T) => number) => median(map.get(name)!.map(f));
    const spread = <T>(map: Map<string, T[]>, name: string, f: (t: T) => number) => {
      const v = map.get(name)!.map(f);
      return `${fmt(quantile(v, 0))}–${fmt(quantile(v, 1))}`;
    };
    const frameDraws = (r: Round) => median(r.frames.map((f) => f.draws));
    const frameReadbacks = (r: Round) => median(r.frames.map((f) => f.readbacks));
    const lines: string[] = [];
    const header = ['', ...names.flatMap((n) => (n === 'bare' ? [n] : [n, `${n}/bare`])), 'goal'];
    const widths = header.map((h, i) => (i === 0 ? 30 : Math.max(12, h.length + 2)));
    const row = (label: string, values: Record<string, number>, goal: string, diff = false, digits = 1) => {
      const cells = [label.padEnd(widths[0]!)];
      let w = 1;
      for (const n of names) {
        cells.push(col(fmt(values[n]!, digits), widths[w++]));
        if (n !== 'bare') {
          const d = values[n]! - values['bare']!;
          cells.push(col(diff ? `${d >= 0 ? '+' : ''}${fmt(d, digits)}` : ratio(values[n]!, values['bare']!), widths[w++]));
        }
      }
      cells.push(`  ${goal}`);
      lines.push(cells.join(''));
    };
    const per = (f: (r: Round) => number) => Object.fromEntries(names.map((n) => [n, of(rounds, n, f)]));
    const perFloor = (f: (r: Round) => number) => Object.fromEntries(names.map((n) => [n, of(floors, n, f)]));
    lines.push(header.map((h, i) => (i === 0 ? h.padEnd(widths[0]!) : col(h, widths[i]))).join(''));
    row('per move: main thread (ms)', per((r) => r.task), '≤ 1.10×');
    row('  of which CPU (thread time)', per((r) => r.cpu), '');
    row('  script', per((r) => r.script), '');
    row('  style + layout', per((r) => r.style + r.layout), '');
    row('  harness floor (no move)', perFloor((r) => r.task), '');
    row('  wall clock per move', per((r) => r.wall), '');
    const traced = (f: (t: ReadbackTrace) => number) =>
      Object.fromEntries(names.map((n) => [n, f(readbacks.get(n)!) / options.moves]));
    row('  in ReadPixels (1 traced round)', traced((t) => t.readPixelsMs), '');
    row('    by the compositor (Commit)', traced((t) => t.inCommitMs), '');
    row('first frame (ms)', Object.fromEntries(names.map((n) => [n, of(loads, n, (l) => l.firstFrameMs)])), '≤ 1.10×');
    row('  first draw call (ms)', Object.fromEntries(names.map((n) => [n, of(loads, n, (l) => l.firstDrawMs)])), '');
    const programs = Object.fromEntries(names.map((n) => [n, of(loads, n, (l) => l.programsByFirstFrame)]));
    row('  shader programs linked by then', programs, '', true, 0);
    row('draw calls per frame (drag)', per(frameDraws), 'fewer', false, 0);
    row('  in the first frame', Object.fromEntries(names.map((n) => [n, of(loads, n, (l) => l.firstFrameDraws)])), '', false, 0);
    row('  rendered frames per move', per((r) => r.frames.length / options.moves), '', false, 2);
    row('page readbacks per frame (drag)', per(frameReadbacks), '0 for a single view', true, 0);
    const kb = (bytes: number) => bytes / 1024;
    row('gzip JS (KB)', Object.fromEntries(names.map((n) => [n, kb(untimed.get(n)!.jsGzipBytes)])), '≤ bare + 25 KB', true);
    row('  raw JS (KB)', Object.fromEntries(names.map((n) => [n, kb(untimed.get(n)!.jsBytes)])), '', true);

    // A drag that did not redraw once per move measured something else: say so, and fail the run.
    const invalid = names.filter((n) => Math.abs(of(rounds, n, (r) => r.frames.length) / options.moves - 1) > 0.05);
    const verdict = (ok: boolean) => (ok ? 'met' : 'NOT met');
    const app = 'app';
    const perMoveRatio = of(rounds, app, (r) => r.task) / of(rounds, 'bare', (r) => r.task);
    const firstFrameRatio = of(loads, app, (l) => l.firstFrameMs) / of(loads, 'bare', (l) => l.firstFrameMs);
    const jsDiffKb = kb(untimed.get(app)!.jsGzipBytes - untimed.get('bare')!.jsGzipBytes);

    console.log('');
    const loadAverage = loadavg().map((x) => x.toFixed(1)).join(', ');
    console.log(
      `bench:ui — ${options.rounds} rounds × ${options.moves} moves, ${options.loads} loads; medians. ` +
        `Load average ${loadAverage} on ${availableParallelism()} cores (above that, wall-clock figures swell).`,
    );
    console.log(lines.join('\n'));
    console.log('');
    console.log(
      `goals (app vs bare): per move ${ratio(perMoveRatio, 1)} ≤ 1.10×: ${verdict(perMoveRatio <= 1.1)}; ` +
        `first frame ${ratio(firstFrameRatio, 1)} ≤ 1.10×: ${verdict(firstFrameRatio <= 1.1)}; ` +
        `gzip JS +${fmt(jsDiffKb)} KB ≤ +25 KB: ${verdict(jsDiffKb <= 25)}`,
    );
    for (const n of invalid) {
      console.log(`INVALID: ${n} did not draw one frame per pointer move (see "rendered frames per move"); its per-move`);
      console.log('  figures do not measure a drag. Does the page still turn the cube when dragged?');
      process.exitCode = 1;
    }
    console.log('');
    console.log('spread (min–max over rounds or loads):');
    for (const n of names) {
      const pairs = rounds.get(n)!.map((r, i) => r.task / rounds.get('bare')![i]!.task);
      console.log(
        `  ${n.padEnd(12)} per move ${spread(rounds, n, (r) => r.task)} ms` +
          (n === 'bare'
            ? ''
            : ` (ratio to bare in the same round: median ${fmt(median(pairs), 2)}, ${fmt(quantile(pairs, 0), 2)}–${fmt(quantile(pairs, 1), 2)})`) +
          `; first frame ${spread(loads, n, (l) => l.firstFrameMs)} ms (untimed first load ${fmt(untimed.get(n)!.firstFrameMs)})` +
          `; draw calls per frame ${[...new Set(rounds.get(n)!.flatMap((r) => r.frames.map((f) => f.draws)))].sort((a, b) => a - b).join(', ')}`,
      );
    }
    console.log('');
    console.log('console (Chromium reports "GPU stall due to ReadPixels" once per WebGL context, then no more):');
    for (const n of names) {
      const c = loadConsole.get(n)!;
      const d = lives.find((l) => l.kind.name === n)!.counts;
      const loadCount = options.loads + 1;
      const dragCount = rounds.get(n)!.length + floors.get(n)!.length + 1 + (options.profile ? 1 : 0); // + the traced one
      console.log(
        `  ${n.padEnd(12)} ${loadCount} loads: ${c.warnings} warnings, ${c.errors} errors, ReadPixels stall in ` +
          `${stalledLoads.get(n)} of ${loadCount}; ${dragCount} drag rounds after them on one page: ` +
          `${d.warnings} warnings, ${d.errors} errors`,
      );
      for (const sample of new Set([...c.samples, ...d.samples])) console.log(`      ${sample}`);
    }
    console.log('');
    console.log('scripts:', names.map((n) => `${n}: ${untimed.get(n)!.scripts.join(', ')}`).join('; '));
    for (const [n, top] of profiles) {
      console.log('');
      console.log(`CPU profile of one drag round, ${n}: self time (sampled, 0.2 ms)`);
      for (const line of top) console.log(`  ${line}`);
    }
    for (const live of lives) await live.context.close();
    log('done');
  } finally {
    await browser?.close();
    await server?.close();
    rmSync(work, { recursive: true, force: true });
  }
}
