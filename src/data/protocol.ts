/**
 * The messages between the page and the data worker (./worker.ts, served by ./host.ts). Both sides import this.
 *
 * Every request carries a job number chosen by the page; every reply names the job it belongs to. Jobs run one at a
 * time, in the order sent. A job ends with exactly one of: its result ('layout' comes before 'loaded'), 'cancelled'
 * or 'failed'; 'progress' may come any number of times before that. The worker keeps the last table it read and the
 * rotations made from it, so 'columns', 'convert' and 'plots' work on those without sending the data back.
 * Float64Arrays in replies are the page's own copies, transferred (not cloned).
 */

import type { ColumnGuess, GuessDefaults } from './guess';
import type { ColumnSpec, OutputSpec } from './forms';
import type { TableLayout } from './layout';
import type { PlotData, PlotOptions } from './plots';
import type { ReadSummary } from './rotations';
import type { RefusalMode } from './table';

export interface LoadRequest {
  readonly type: 'load';
  readonly job: number;
  /** A File (a Blob) from the picker or a drop, or pasted text. */
  readonly source: Blob | string;
  readonly onRefused: RefusalMode;
  /** What the guess uses where names and numbers leave the sequence or units open (the panel's settings). */
  readonly defaults: GuessDefaults;
  /** The columns; if absent, the guess (sent in 'layout') is used. */
  readonly spec?: ColumnSpec;
  /** The layout; if absent, the one found from the first lines (sent in 'layout'). */
  readonly layout?: TableLayout;
}

/** Reads the last table again with other columns (after the user corrects the guess). */
export interface ColumnsRequest {
  readonly type: 'columns';
  readonly job: number;
  readonly spec: ColumnSpec;
  readonly onRefused: RefusalMode;
}

/** The last rotations read, as CSV. */
export interface ConvertRequest {
  readonly type: 'convert';
  readonly job: number;
  readonly output: OutputSpec;
}

/** The curves of the last rotations read. */
export interface PlotsRequest {
  readonly type: 'plots';
  readonly job: number;
  readonly options: PlotOptions;
}

/** Stops a job (queued or running); it replies 'cancelled'. An unknown or finished job is ignored. */
export interface CancelRequest {
  readonly type: 'cancel';
  readonly job: number;
}

export type DataRequest = LoadRequest | ColumnsRequest | ConvertRequest | PlotsRequest | CancelRequest;

export type DataStage = 'read' | 'columns' | 'convert' | 'plots';

export interface ProgressMessage {
  readonly type: 'progress';
  readonly job: number;
  readonly stage: DataStage;
  readonly rowsDone: number;
  /** Of the stage, in [0, 1]: bytes read while reading, rows done afterwards. */
  readonly fraction: number;
  /** Rows done per second of this stage so far. */
  readonly rowsPerSecond: number;
}

/** The layout found and the guess of the columns: sent before reading every row, so the page can show them at once. */
export interface LayoutMessage {
  readonly type: 'layout';
  readonly job: number;
  readonly layout: TableLayout;
  readonly guess: ColumnGuess;
}

/** The rotations read ('load' and 'columns'). */
export interface LoadedMessage {
  readonly type: 'loaded';
  readonly job: number;
  readonly layout: TableLayout;
  readonly spec: ColumnSpec;
  readonly summary: ReadSummary;
  /** summaryText(summary): "N rows read, M refused." and what else the user should know. */
  readonly summaryText: string;
  /** The time column's header name, or null (no header, or no time column). */
  readonly timeName: string | null;
  /** RotationSeries.time: one per row, or null. */
  readonly time: Float64Array | null;
  /** RotationSeries.quaternions: w, x, y, z per row, unit. */
  readonly quaternions: Float64Array;
  /** RotationSeries.lines: the file line of each row. */
  readonly lines: Uint32Array;
  /** Milliseconds reading the text (0 for 'columns') and turning rows into rotations. */
  readonly readMs: number;
  readonly columnsMs: number;
}

export interface ConvertedMessage {
  readonly type: 'converted';
  readonly job: number;
  /** text/csv, UTF-8. */
  readonly csv: Blob;
  readonly byteLength: number;
  readonly rowCount: number;
  /** Rows at gimbal lock (Euler output only; the first angle is 0 there). */
  readonly gimbalLockRows: number;
  readonly ms: number;
}

export interface PlotsMessage {
  readonly type: 'plots';
  readonly job: number;
  readonly plots: PlotData;
  readonly ms: number;
}

export interface CancelledMessage {
  readonly type: 'cancelled';
  readonly job: number;
}

/** The job could not be done; `message` is for the user (a RangeError's), e.g. "There are no rows of numbers here…". */
export interface FailedMessage {
  readonly type: 'failed';
  readonly job: number;
  readonly message: string;
}

export type DataResponse =
  | ProgressMessage
  | LayoutMessage
  | LoadedMessage
  | ConvertedMessage
  | PlotsMessage
  | CancelledMessage
  | FailedMessage;
