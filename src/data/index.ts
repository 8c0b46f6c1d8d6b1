/**
 * Files of rotations, without the DOM: reading (./layout.ts, ./table.ts, ./guess.ts, ./rotations.ts), converting
 * (./convert.ts), the curves for plots (./plots.ts), and the worker that does all of it off the page's thread
 * (./protocol.ts, ./host.ts, ./worker.ts, ./client.ts). Load it with a dynamic import: the page does not need it until
 * data is opened.
 */

export { createDataClient, startDataWorker, DataJobCancelled, type DataClient, type DataJob, type DataWorkerLike, type JobCallbacks, type LoadOptions } from './client';
export { csvInSteps, csvText, convertSeries, rowConverter, type Converted, type CsvOutput, type RowConverter } from './convert';
export { MAX_SHORTEST_LENGTH, readDecimal, writeShortest } from './decimal';
export {
  DATA_FORMS,
  FORM_LABELS,
  FORM_WIDTH,
  columnsFor,
  requireColumnSpec,
  requireOutputSpec,
  rotationColumnNames,
  withForm,
  withTimeColumn,
  type ColumnSpec,
  type DataForm,
  type OutputSpec,
} from './forms';
export { guessColumns, nameKey, type ColumnGuess, type GuessDefaults } from './guess';
export { createDataHost, yieldToEventLoop, type DataHost, type Post } from './host';
export { SAMPLE_ROWS, scanLayout, splitFields, type Delimiter, type ScannedLayout, type TableLayout } from './layout';
export { plotData, plotDataInSteps, type PlotData, type PlotOptions } from './plots';
export type * from './protocol';
export {
  UNIT_TOLERANCE,
  readRotations,
  readRotationsInSteps,
  rowReader,
  summaryText,
  type ReadRotations,
  type ReadSummary,
  type RotationSeries,
} from './rotations';
export { MAX_LISTED_REFUSALS, createTableReader, readTable, type NumberTable, type Refusal, type RefusalMode, type TableReader } from './table';
