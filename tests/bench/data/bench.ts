/**
 * `npm run bench:data` (a benchmark, not a test; started by ./run.mjs, which bundles this file and src/data with Vite
 * into one module, as the app ships the worker, and runs it in Node).
 *
 * 1. Writes a file of 1,000,000 rows `t,qx,qy,qz,qw` (deterministic random unit quaternions, Shoemake 1992; every
 *    number at full precision, String(x); t = 0.01·i): about 88 MB.
 * 2. Times the data worker's own code (src/data/host.ts, the worker minus `self`) on it: reading the File (a Blob
 *    from fs.openAsBlob, in chunks, as from the file picker) into unit quaternions, converting them to Euler angles
 *    'ZYX' (intrinsic, degrees) as CSV, and writing the CSV to disk.
 * 3. Times the same work in NumPy + SciPy (./scipy_bench.py: loadtxt, from_quat(...).as_euler('ZYX'), savetxt with
 *    '%.17g'), installing Debian's python3-numpy and python3-scipy if missing (as root) or saying how.
 * 4. Checks that both outputs agree: the time column bit for bit, the angles to 1e-12 rad after wrapping; rows that
 *    differ more (gimbal lock, where SciPy sets the third angle to 0 and ARCBALL the first) must be the same rotation.
 * 5. Prints both times per stage and the ratio.
 *
 * Environment: BENCH_DATA_ROWS (default 1000000), BENCH_DATA_KEEP=1 keeps the files (their folder is printed).
 */

import { spawnSync } from 'node:child_process';
import { closeSync, mkdtempSync, openAsBlob, openSync, readFileSync, rmSync, statSync, writeSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { convertSeries } from '../../../src/data/convert';
import type { OutputSpec } from '../../../src/data/forms';
import { createDataHost } from '../../../src/data/host';
import { scanLayout } from '../../../src/data/layout';
import type { ConvertedMessage, DataResponse, LoadedMessage } from '../../../src/data/protocol';
import { readTable, type NumberTable } from '../../../src/data/table';
import { eulerSequenceToQuat, quatAngleBetween } from '../../../src/math';

const PYTHON = '/usr/bin/python3';
const DEG = Math.PI / 180;
const OUTPUT: OutputSpec = { form: 'euler', sequence: 'ZYX', units: 'deg', matrixMeaning: 'active', quatSigns: 'asRead', unwrap: false };

/** splitmix32 (Vigna), two draws per double: 53 random bits in [0, 1). */
function random(seed: number): () => number {
  let state = seed >>> 0;
  const next32 = (): number => {
    state = (state + 0x9e3779b9) >>> 0;
    let z = state;
    z = Math.imul(z ^ (z >>> 16), 0x85ebca6b) >>> 0;
    z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35) >>> 0;
    return (z ^ (z >>> 16)) >>> 0;
  };
  return () => ((next32() >>> 5) * 67108864 + (next32() >>> 6)) / 9007199254740992;
}

/** The input file: header `t,qx,qy,qz,qw`, then uniformly random unit quaternions (Shoemake 1992), scalar last. */
function writeInput(path: string, rows: number): void {
  const next = random(0x5eed);
  const fd = openSync(path, 'w');
  try {
    writeSync(fd, 't,qx,qy,qz,qw\n');
    let lines: string[] = [];
    for (let i = 0; i < rows; i++) {
      const u1 = next(), u2 = next(), u3 = next();
      const a = Math.sqrt(1 - u1), b = Math.sqrt(u1);
      const x = a * Math.sin(2 * Math.PI * u2), y = a * Math.cos(2 * Math.PI * u2);
      const z = b * Math.sin(2 * Math.PI * u3), w = b * Math.cos(2 * Math.PI * u3);
      lines.push(`${String(i * 0.01)},${String(x)},${String(y)},${String(z)},${String(w)}\n`);
      if (lines.length === 10_000) {
        writeSync(fd, lines.join(''));
        lines = [];
      }
    }
    writeSync(fd, lines.join(''));
  } finally {
    closeSync(fd);
  }
}

/** Seconds of wall clock and of CPU (all the process's threads: V8 compiles and collects garbage on its own). */
interface Time {
  readonly wall: number;
  readonly cpu: number;
}

function stopwatch(): () => Time {
  const wall = performance.now();
  const cpu = process.cpuUsage();
  return () => {
    const used = process.cpuUsage(cpu);
    return { wall: (performance.now() - wall) / 1000, cpu: (used.user + used.system) / 1e6 };
  };
}

interface OurTimes {
  /** Text → unit quaternions (the 'load' job), with its two parts (wall clock, as the worker reports them). */
  readonly load: Time;
  readonly readSeconds: number;
  readonly columnsSeconds: number;
  /** Unit quaternions → Euler angles → CSV text (the 'convert' job). */
  readonly convert: Time;
  /** The CSV Blob to a file. */
  readonly write: Time;
  readonly total: Time;
  /** Not in the total: unit quaternions → Euler angles, as numbers only. */
  readonly eulerOnly: Time;
  readonly rows: number;
}

/** The data worker's code on the file: load (read + columns), convert, write the Blob to disk. */
async function runOurs(input: string, output: string): Promise<OurTimes> {
  const messages: DataResponse[] = [];
  const host = createDataHost((message) => messages.push(message));
  const total = stopwatch();
  const load = stopwatch();
  const file = await openAsBlob(input);
  host.handle({ type: 'load', job: 1, source: file, onRefused: 'stop', defaults: { sequence: 'ZYX', units: 'deg' } });
  await host.idle();
  const loadTime = load();
  const loaded = messages.find((m): m is LoadedMessage => m.type === 'loaded');
  if (!loaded) throw new Error(`The load did not finish: ${JSON.stringify(messages.filter((m) => m.type !== 'progress'))}`);
  const { spec } = loaded;
  if (spec.form !== 'quat-xyzw' || spec.timeColumn !== 0 || spec.columns.join() !== '1,2,3,4') {
    throw new Error(`The guess should be t + x, y, z, w, but is ${JSON.stringify(spec)}.`);
  }
  if (loaded.summary.refusedCount !== 0) throw new Error(`Rows were refused: ${loaded.summaryText}`);
  const convert = stopwatch();
  host.handle({ type: 'convert', job: 2, output: OUTPUT });
  await host.idle();
  const convertTime = convert();
  const converted = messages.find((m): m is ConvertedMessage => m.type === 'converted');
  if (!converted) throw new Error(`The conversion did not finish: ${JSON.stringify(messages.filter((m) => m.type === 'failed'))}`);
  // As a download saves it: the Blob, streamed to the file.
  const write = stopwatch();
  const fd = openSync(output, 'w');
  try {
    for await (const chunk of converted.csv.stream()) writeSync(fd, chunk);
  } finally {
    closeSync(fd);
  }
  const writeTime = write();
  const totalTime = total();

  const series = { rowCount: loaded.summary.rowCount, time: loaded.time, quaternions: loaded.quaternions, lines: loaded.lines };
  const euler = stopwatch();
  convertSeries(series, OUTPUT);
  const eulerOnly = euler();

  return {
    load: loadTime,
    readSeconds: loaded.readMs / 1000,
    columnsSeconds: loaded.columnsMs / 1000,
    convert: convertTime,
    write: writeTime,
    total: totalTime,
    eulerOnly,
    rows: loaded.summary.rowCount,
  };
}

interface TheirStages {
  readonly loadtxt: number;
  readonly convert: number;
  readonly savetxt: number;
  readonly total: number;
}

interface TheirTimes {
  readonly rows: number;
  readonly wall: TheirStages;
  readonly cpu: TheirStages;
  readonly numpy: string;
  readonly scipy: string;
  readonly python: string;
}

/** Whether /usr/bin/python3 has NumPy and SciPy; installs Debian's packages as root if not. Else says how, and why. */
function ensureScipy(): string | null {
  const probe = (): boolean => spawnSync(PYTHON, ['-c', 'import numpy, scipy.spatial.transform'], { stdio: 'ignore' }).status === 0;
  if (probe()) return null;
  if (process.getuid?.() === 0) {
    console.log('NumPy or SciPy is missing from /usr/bin/python3: installing python3-numpy and python3-scipy with apt-get …');
    const install = (): boolean => spawnSync('apt-get', ['install', '-y', 'python3-numpy', 'python3-scipy'], { stdio: 'inherit' }).status === 0;
    if (!install()) {
      spawnSync('apt-get', ['update'], { stdio: 'inherit' });
      install();
    }
    if (probe()) return null;
  }
  return `${PYTHON} lacks NumPy or SciPy. Install them with: sudo apt-get install python3 python3-numpy python3-scipy`;
}

function runTheirs(input: string, output: string): TheirTimes {
  const script = join(dirname(fileURLToPath(import.meta.url)), 'scipy_bench.py');
  const result = spawnSync(PYTHON, [script, input, output], { encoding: 'utf8', maxBuffer: 1 << 20 });
  if (result.status !== 0) throw new Error(`scipy_bench.py failed (${result.status}): ${result.stderr}`);
  return JSON.parse(result.stdout.trim().split('\n').at(-1)!) as TheirTimes;
}

/** Reads a CSV the way the app does (for the check; not timed). */
function readCsv(path: string): NumberTable {
  const bytes = readFileSync(path);
  const head = new TextDecoder().decode(bytes.subarray(0, 1 << 16));
  const { layout } = scanLayout(head, bytes.length <= 1 << 16);
  return readTable(bytes, layout, { onRefused: 'skip' });
}

interface Agreement {
  readonly rows: number;
  readonly timeMismatches: number;
  /** Largest angle difference, wrapped into (−180°, 180°], in radians, over rows within 1e-12 rad. */
  readonly worstAngle: number;
  /** Rows where some angle differs by more than 1e-12 rad. */
  readonly differentAngles: number;
  /** Of those, the largest geodesic angle between the two rotations (radians). */
  readonly worstRotation: number;
}

function compare(ours: NumberTable, theirs: NumberTable): Agreement {
  if (ours.rowCount !== theirs.rowCount || ours.columnCount !== 4 || theirs.columnCount !== 4) {
    throw new Error(`The outputs differ in shape: ${ours.rowCount}×${ours.columnCount} and ${theirs.rowCount}×${theirs.columnCount}.`);
  }
  let timeMismatches = 0, worstAngle = 0, differentAngles = 0, worstRotation = 0;
  const a = ours.values, b = theirs.values;
  for (let r = 0; r < ours.rowCount; r++) {
    const o = 4 * r;
    if (!Object.is(a[o], b[o])) timeMismatches++;
    let rowWorst = 0;
    for (let i = 1; i < 4; i++) {
      let d = (a[o + i]! - b[o + i]!) % 360;
      if (d > 180) d -= 360;
      if (d <= -180) d += 360;
      rowWorst = Math.max(rowWorst, Math.abs(d) * DEG);
    }
    if (rowWorst <= 1e-12) {
      worstAngle = Math.max(worstAngle, rowWorst);
      continue;
    }
    differentAngles++;
    const angles = (v: Float64Array): [number, number, number] => [v[o + 1]! * DEG, v[o + 2]! * DEG, v[o + 3]! * DEG];
    worstRotation = Math.max(worstRotation, quatAngleBetween(eulerSequenceToQuat(angles(a), 'ZYX'), eulerSequenceToQuat(angles(b), 'ZYX')));
  }
  return { rows: ours.rowCount, timeMismatches, worstAngle, differentAngles, worstRotation };
}

const seconds = (x: number): string => `${x.toFixed(3)} s`.padStart(10);
const line = (label: string, wall: number | null, cpu: number | null): void =>
  console.log(`  ${label.padEnd(64)}${wall === null ? ''.padStart(10) : seconds(wall)}${cpu === null ? '' : seconds(cpu)}`);

export async function main(): Promise<void> {
  const rows = Number(process.env['BENCH_DATA_ROWS'] ?? 1_000_000);
  const dir = mkdtempSync(join(tmpdir(), 'arcball-bench-data-'));
  const input = join(dir, 'quaternions.csv');
  const ourOutput = join(dir, 'euler-arcball.csv');
  const theirOutput = join(dir, 'euler-scipy.csv');
  try {
    process.stdout.write(`Writing ${rows} rows of t, x, y, z, w … `);
    writeInput(input, rows);
    const megabytes = statSync(input).size / 1e6;
    console.log(`${megabytes.toFixed(1)} MB (${input})`);

    const missing = ensureScipy();
    console.log("Timing ARCBALL's data worker code in Node …");
    const ours = await runOurs(input, ourOutput);
    if (ours.rows !== rows) throw new Error(`ARCBALL read ${ours.rows} rows of ${rows}.`);
    if (missing) {
      console.log(`\nARCBALL: ${seconds(ours.total.wall)} for ${rows} rows (CPU ${seconds(ours.total.cpu)}).`);
      console.log(`No comparison: ${missing}`);
      process.exitCode = 1;
      return;
    }
    console.log('Timing NumPy + SciPy …');
    const theirs = runTheirs(input, theirOutput);
    if (theirs.rows !== rows) throw new Error(`NumPy read ${theirs.rows} rows of ${rows}.`);

    console.log('Checking that both outputs agree …');
    const agreement = compare(readCsv(ourOutput), readCsv(theirOutput));

    console.log('');
    console.log(`${rows} rows (${megabytes.toFixed(1)} MB): text t, x, y, z, w → unit quaternions → Euler angles 'ZYX' (intrinsic), degrees → CSV`);
    console.log(`  ${''.padEnd(64)}${'wall'.padStart(10)}${'CPU'.padStart(10)}`);
    console.log(`ARCBALL's data worker code (Node ${process.versions.node}, one Vite bundle)`);
    line(`read the text into unit quaternions (read ${ours.readSeconds.toFixed(3)} s, columns ${ours.columnsSeconds.toFixed(3)} s)`, ours.load.wall, ours.load.cpu);
    line('unit quaternions → Euler angles → CSV text', ours.convert.wall, ours.convert.cpu);
    line('write the CSV file', ours.write.wall, ours.write.cpu);
    line('total', ours.total.wall, ours.total.cpu);
    console.log(`NumPy ${theirs.numpy} + SciPy ${theirs.scipy} (Python ${theirs.python})`);
    line('numpy.loadtxt', theirs.wall.loadtxt, theirs.cpu.loadtxt);
    line("Rotation.from_quat(...).as_euler('ZYX', degrees=True)", theirs.wall.convert, theirs.cpu.convert);
    line("numpy.savetxt, '%.17g' (writes the file)", theirs.wall.savetxt, theirs.cpu.savetxt);
    line('total', theirs.wall.total, theirs.cpu.total);
    console.log('');
    const wallRatio = ours.total.wall / theirs.wall.total;
    const cpuRatio = ours.total.cpu / theirs.cpu.total;
    const verdict = (r: number): string => (r <= 0.25 ? 'goal met' : r <= 1 ? 'faster, goal not met' : 'SLOWER');
    console.log(`Ratio ARCBALL / NumPy+SciPy, end to end (goal ≤ 0.25, at least ≤ 1.0): wall clock ${wallRatio.toFixed(3)} (${verdict(wallRatio)}), CPU ${cpuRatio.toFixed(3)} (${verdict(cpuRatio)}).`);
    console.log(`  By stage (CPU): reading ${(ours.load.cpu / theirs.cpu.loadtxt).toFixed(2)} of loadtxt; converting and writing ${((ours.convert.cpu + ours.write.cpu) / (theirs.cpu.convert + theirs.cpu.savetxt)).toFixed(2)} of as_euler + savetxt.`);
    console.log(`  Not in the total: ARCBALL's quaternions → Euler angles alone, as numbers: ${seconds(ours.eulerOnly.wall).trim()} wall, ${seconds(ours.eulerOnly.cpu).trim()} CPU (SciPy: ${seconds(theirs.cpu.convert).trim()} CPU).`);
    const busyOurs = ours.total.wall / ours.total.cpu, busyTheirs = theirs.wall.total / theirs.cpu.total;
    if (busyOurs > 1.3 || busyTheirs > 1.3) {
      console.log(
        `  The machine was busy: the wall clock was ${busyOurs.toFixed(1)}× the CPU time for ARCBALL and ${busyTheirs.toFixed(1)}× for NumPy+SciPy, ` +
          'at different moments, so the wall-clock ratio says more about the load than about the code: the CPU ratio is the fair one.',
      );
    }
    console.log(
      `Agreement over ${agreement.rows} rows: time column ${agreement.timeMismatches === 0 ? 'bit for bit' : `${agreement.timeMismatches} rows differ`}; ` +
        `angles within ${agreement.worstAngle.toExponential(2)} rad (wrapped) in ${agreement.rows - agreement.differentAngles} rows; ` +
        `${agreement.differentAngles} rows differ more (gimbal lock conventions), all the same rotation to ${agreement.worstRotation.toExponential(2)} rad.`,
    );
    if (agreement.timeMismatches > 0 || agreement.worstRotation > 1e-12) {
      process.exitCode = 1;
      console.log('The outputs do NOT agree.');
    }
    if (process.env['BENCH_DATA_KEEP'] === '1') console.log(`Files kept in ${dir}`);
  } finally {
    if (process.env['BENCH_DATA_KEEP'] !== '1') rmSync(dir, { recursive: true, force: true });
  }
}
