/**
 * The Data region: open a file (data.file, or a drop on the page) or paste text (data.text, "Load"); the columns as
 * guessed, to correct (data.form, data.sequence, data.units, data.matrixMeaning, data.time, and which column is each
 * component, data.column.<component>); skip rows that cannot be read or stop at the first (data.refused); the summary
 * "N rows read, M refused" (role status) and the refused rows, each "line K: …"; a progress bar with the rows done,
 * the rows per second and Cancel; and the conversion of every row (convert.form, convert.sequence, convert.units,
 * convert.matrixMeaning, convert.signs, convert.unwrap, "Download CSV"). All the work is the data worker's
 * (src/data/client.ts); this only asks it and shows its answers.
 */

import {
  DATA_FORMS,
  DataJobCancelled,
  FORM_LABELS,
  withForm,
  withTimeColumn,
  type ColumnGuess,
  type ColumnSpec,
  type DataClient,
  type DataForm,
  type DataJob,
  type LoadedMessage,
  type OutputSpec,
  type PlotData,
  type ProgressMessage,
  type RefusalMode,
  type TableLayout,
} from '../../data';
import { EULER_SEQUENCES, type EulerSequence } from '../../math';
import type { ConventionsStore } from '../../store';
import type { AngleUnit, MatrixMeaning } from '../../text/conventions';
import { describeSequenceInWords } from '../../text/eulerForm';
import { element, radioGroup } from '../dom';

export interface LoadedData {
  readonly message: LoadedMessage;
  /** Why the time column is not played by (it goes back), or null. */
  readonly timeNote: string | null;
}

export interface DataPanelOptions {
  /** A new series was read (or read again with other columns). */
  onLoaded(data: LoadedData): void;
  /** The plots' curves for the last series, in the panel's sequence and units. */
  onPlots(plots: PlotData, data: LoadedData): void;
}

export interface DataPanel {
  load(source: Blob | string, name: string): void;
  dispose(): void;
}

/** Each form's components, in the form's own order: the names of the column selects and their labels. */
const COMPONENTS: Readonly<Record<DataForm, readonly (readonly [string, string])[]>> = {
  'quat-wxyz': [['w', 'w (scalar)'], ['x', 'x'], ['y', 'y'], ['z', 'z']],
  'quat-xyzw': [['x', 'x'], ['y', 'y'], ['z', 'z'], ['w', 'w (scalar)']],
  euler: [['1', '1st angle'], ['2', '2nd angle'], ['3', '3rd angle']],
  axisAngle: [['x', 'Axis x'], ['y', 'Axis y'], ['z', 'Axis z'], ['angle', 'Angle']],
  rotvec: [['x', 'x'], ['y', 'y'], ['z', 'z']],
  matrix: ['11', '12', '13', '21', '22', '23', '31', '32', '33'].map((ij) => [`r${ij}`, `r${ij}`] as const),
};

const STAGE_WORDS: Readonly<Record<ProgressMessage['stage'], string>> = {
  read: 'Reading',
  columns: 'Turning the rows into rotations',
  convert: 'Converting',
  plots: 'Preparing the plots',
};

const usesSequence = (form: DataForm) => form === 'euler';
const usesUnits = (form: DataForm) => form === 'euler' || form === 'axisAngle';
const isQuaternion = (form: DataForm) => form === 'quat-wxyz' || form === 'quat-xyzw';

const grouped = new Intl.NumberFormat('en-US');
const rounded = new Intl.NumberFormat('en-US', { maximumSignificantDigits: 3 });

function select(name: string, options: readonly (readonly [string, string])[]): HTMLSelectElement {
  return element('select', { name }, ...options.map(([value, label]) => element('option', { value }, label)));
}

function labelled(legend: string, control: HTMLElement, extraClass = ''): HTMLLabelElement {
  return element('label', { class: `setting ${extraClass}`.trim() }, element('span', { class: 'setting-legend' }, legend), control);
}

/** The radios of a group built by radioGroup, in the order of its options. */
const radiosOf = (fieldset: HTMLFieldSetElement): HTMLInputElement[] => [...fieldset.querySelectorAll<HTMLInputElement>('input[type="radio"]')];

function unitRadios(name: string): { fieldset: HTMLFieldSetElement; get(): AngleUnit; set(u: AngleUnit): void; radios: HTMLInputElement[] } {
  const fieldset = radioGroup(name, 'Angle unit', [
    ['deg', 'degrees'],
    ['rad', 'radians'],
  ]);
  const radios = radiosOf(fieldset);
  return {
    fieldset,
    radios,
    get: () => (radios[1]!.checked ? 'rad' : 'deg'),
    set: (u) => {
      radios[0]!.checked = u === 'deg';
      radios[1]!.checked = u === 'rad';
    },
  };
}

const SEQUENCE_OPTIONS = EULER_SEQUENCES.map((s) => [s, describeSequenceInWords(s)] as const);
const MEANING_OPTIONS = [
  ['active', 'Active: v′ = R·v (turns vectors)'],
  ['passive', 'Passive: the DCM Rᵀ (frame transformation)'],
] as const;

/** A form and its conventions, named `${prefix}.…`: the file's columns (data) or the output (convert). */
function rotationChoice(prefix: 'data' | 'convert') {
  const form = select(`${prefix}.form`, DATA_FORMS.map((f) => [f, FORM_LABELS[f]] as const));
  const sequence = select(`${prefix}.sequence`, SEQUENCE_OPTIONS);
  const units = unitRadios(`${prefix}.units`);
  const meaning = select(`${prefix}.matrixMeaning`, MEANING_OPTIONS);
  const sequenceLabel = labelled('Euler sequence', sequence);
  const meaningLabel = labelled('Matrix meaning', meaning);
  return {
    form,
    sequence,
    units,
    meaning,
    elements: [labelled('Form', form), sequenceLabel, units.fieldset, meaningLabel],
    set(c: { readonly sequence: EulerSequence; readonly units: AngleUnit; readonly matrixMeaning: MatrixMeaning }) {
      sequence.value = c.sequence;
      units.set(c.units);
      meaning.value = c.matrixMeaning;
    },
    /** Shows only the conventions `f` has. */
    showFor(f: DataForm) {
      sequenceLabel.hidden = !usesSequence(f);
      units.fieldset.hidden = !usesUnits(f);
      meaningLabel.hidden = f !== 'matrix';
    },
  };
}

export function connectDataPanel(
  root: HTMLElement,
  client: DataClient,
  conventions: ConventionsStore,
  options: DataPanelOptions,
): DataPanel {
  const controller = new AbortController();
  const { signal } = controller;
  const on = (target: EventTarget, type: string, listener: () => void) => target.addEventListener(type, listener, { signal });

  // --- Building -------------------------------------------------------------------------------------------
  const file = element('input', { type: 'file', name: 'data.file', accept: '.csv,.tsv,.txt,.dat,text/csv,text/plain,text/tab-separated-values' });
  const text = element('textarea', { name: 'data.text', rows: '4', spellcheck: 'false', autocomplete: 'off' });
  const loadButton = element('button', { type: 'button' }, 'Load');
  const refusedChoice = radioGroup(
    'data.refused',
    'Rows that cannot be read',
    [
      ['skip', 'skip them (each is listed)'],
      ['stop', 'stop reading at the first'],
    ],
    'skip',
  );
  const refusedRadios = radiosOf(refusedChoice);
  const mode = (): RefusalMode => (refusedRadios[1]!.checked ? 'stop' : 'skip');

  const columns = rotationChoice('data');
  const { form, sequence, units, meaning } = columns;
  const time = select('data.time', [['none', 'none']]);
  const columnsBox = element('div', { class: 'data-column-choice' });
  const guessNotes = element('ul', { class: 'note data-guess' });
  const columnsGroup = element(
    'div',
    { class: 'data-columns', role: 'group', 'aria-label': 'Columns' },
    element('h3', {}, 'What the columns are'),
    ...columns.elements,
    labelled('Time column', time),
    element('p', { class: 'setting-legend' }, 'The column of each component, in the form’s order:'),
    columnsBox,
    guessNotes,
  );
  columnsGroup.hidden = true;

  const progress = element('progress', { max: '1', value: '0', 'aria-label': 'Progress' });
  const progressText = element('span', { class: 'data-progress-text' });
  const cancel = element('button', { type: 'button', class: 'secondary' }, 'Cancel');
  const progressBox = element('div', { class: 'data-progress' }, progress, progressText, cancel);
  progressBox.hidden = true;

  const summary = element('p', { role: 'status', class: 'data-summary' });
  const failure = element('p', { role: 'alert', class: 'form-error' });
  failure.hidden = true;
  const refusedIntro = element('p', { class: 'note' });
  const refusedList = element('ul', { class: 'data-refused', 'aria-label': 'Refused rows' });
  const refusedBox = element('div', {}, refusedIntro, refusedList);
  refusedBox.hidden = true;

  const output = rotationChoice('convert');
  const { form: outForm, sequence: outSequence, units: outUnits, meaning: outMeaning } = output;
  const outSigns = select('convert.signs', [
    ['asRead', 'as stored (as read for a file of quaternions, w ≥ 0 otherwise)'],
    ['positive', 'w ≥ 0 (as the panel shows)'],
    ['continuous', 'continuous: no sign flips between rows'],
  ]);
  const unwrap = element('input', { type: 'checkbox', name: 'convert.unwrap' });
  const outSignsLabel = labelled('Quaternion signs', outSigns);
  const unwrapLabel = element('label', { class: 'setting setting-check' }, unwrap, ' Unwrap the angles (no jumps from 180° to −180°)');
  const download = element('button', { type: 'button' }, 'Download CSV');
  const convertStatus = element('p', { class: 'form-status', role: 'status' });
  const convertGroup = element(
    'div',
    { class: 'data-convert', role: 'group', 'aria-label': 'Convert' },
    element('h3', {}, 'Convert every row'),
    ...output.elements,
    outSignsLabel,
    unwrapLabel,
    element('div', { class: 'form-actions' }, download),
    convertStatus,
  );
  convertGroup.hidden = true;

  root.replaceChildren(
    element(
      'p',
      { class: 'note' },
      'A file of rotations: one row each, numbers separated by commas, tabs or spaces, with a decimal point; an optional header row and # comments. ',
      'Everything stays in this browser.',
    ),
    element('div', { class: 'data-source' },
      labelled('Open a file (or drop one on the page)', file),
      element('label', { class: 'field data-text' }, element('span', { class: 'field-label' }, 'Or paste the rows'), text),
      element('div', { class: 'form-actions' }, loadButton),
      refusedChoice,
    ),
    progressBox,
    failure,
    summary,
    refusedBox,
    columnsGroup,
    convertGroup,
  );

  // --- State ----------------------------------------------------------------------------------------------
  const initial = conventions.get();
  const initialChoice = { sequence: initial.eulerSequence, units: initial.units, matrixMeaning: initial.matrixMeaning };
  columns.set(initialChoice);
  outForm.value = 'euler';
  output.set(initialChoice);

  let source: { data: Blob | string; name: string } | null = null;
  let layout: TableLayout | null = null;
  let spec: ColumnSpec | null = null;
  let loaded: LoadedData | null = null;
  const running = new Set<DataJob<unknown>>();
  let plotsJob: DataJob<unknown> | null = null;
  let loadJob: DataJob<unknown> | null = null;
  let downloadUrl: string | null = null;
  let disposed = false;
  /** Set by the Cancel button: a job cancelled because a newer one replaced it says nothing. */
  let cancelledByUser = false;

  const showProgress = (p: ProgressMessage) => {
    progress.value = p.fraction;
    progressText.textContent = `${STAGE_WORDS[p.stage]}: ${grouped.format(p.rowsDone)} rows, ${rounded.format(Math.round(p.rowsPerSecond))} rows per second`;
  };

  /** Runs a job with the progress bar and Cancel; resolves with its result, or undefined if cancelled or refused. */
  async function run<T>(job: DataJob<T>, what: string): Promise<T | undefined> {
    running.add(job);
    cancelledByUser = false;
    progress.value = 0;
    progressText.textContent = `${what}…`;
    progressBox.hidden = false;
    try {
      return await job.result;
    } catch (error) {
      if (disposed) return undefined;
      if (error instanceof DataJobCancelled) {
        if (cancelledByUser) {
          summary.textContent = `${what}: cancelled.${loaded ? ` Still showing the data read before: ${loaded.message.summaryText}` : ''}`;
        }
        return undefined;
      }
      if (error instanceof RangeError) {
        failure.textContent = error.message;
        failure.hidden = false;
        return undefined;
      }
      throw error;
    } finally {
      running.delete(job);
      if (running.size === 0) progressBox.hidden = true;
    }
  }

  const cancelAll = () => [...running].forEach((job) => job.cancel());

  /** The column options: "1: qw", or "1" without a header. */
  const columnOptions = (): [string, string][] => {
    const count = layout?.columnCount ?? 0;
    return Array.from({ length: count }, (_, c) => [String(c), layout?.names?.[c] ? `${c + 1}: ${layout.names[c]}` : String(c + 1)]);
  };

  /** Shows `spec` in the column controls. */
  const showSpec = (s: ColumnSpec) => {
    form.value = s.form;
    columns.set(s);
    columns.showFor(s.form);
    const count = layout?.columnCount ?? 0;
    const options = columnOptions();
    time.replaceChildren(
      element('option', { value: 'none' }, 'none'),
      ...options.map(([value, label]) => element('option', { value: String(Number(value) + 1) }, label)),
    );
    time.value = s.timeColumn === null ? 'none' : String(s.timeColumn + 1);
    columnsBox.replaceChildren(
      ...COMPONENTS[s.form].map(([key, label], i) => {
        const control = select(`data.column.${key}`, options);
        control.value = String(s.columns[i] ?? 0);
        control.addEventListener('change', () => chooseColumn(i, Number(control.value)), { signal });
        return labelled(label, control, 'data-column');
      }),
    );
    columnsGroup.hidden = count === 0;
  };

  const showGuess = (guess: ColumnGuess) => {
    guessNotes.replaceChildren(...guess.notes.map((n) => element('li', {}, n)));
  };

  const clearResults = () => {
    failure.hidden = true;
    failure.textContent = '';
  };

  const timeNoteOf = (message: LoadedMessage): string | null =>
    message.time !== null && message.summary.timeDecreases > 0
      ? 'The time goes back in this file, so playback goes by rows per second and the plots are over the row number.'
      : null;

  const showLoaded = (message: LoadedMessage) => {
    spec = message.spec;
    layout = message.layout;
    loaded = { message, timeNote: timeNoteOf(message) };
    showSpec(message.spec);
    summary.textContent = message.summaryText;
    const { refused, refusedCount } = message.summary;
    refusedList.replaceChildren(...refused.map((r) => element('li', {}, `line ${r.line}: ${r.reason}`)));
    refusedIntro.textContent =
      refusedCount === 0
        ? ''
        : refusedCount > refused.length
          ? `The first ${refused.length} of the ${grouped.format(refusedCount)} rows not read:`
          : `${refusedCount === 1 ? 'The row' : 'The rows'} not read:`;
    refusedBox.hidden = refusedCount === 0;
    convertGroup.hidden = message.summary.rowCount === 0;
    options.onLoaded(loaded);
    void requestPlots();
  };

  async function requestPlots(): Promise<void> {
    if (!loaded || loaded.message.summary.rowCount === 0) return;
    plotsJob?.cancel();
    const c = conventions.get();
    const forData = loaded;
    const job = client.plots({ sequence: c.eulerSequence, units: c.units }, { onProgress: showProgress });
    plotsJob = job;
    const result = await run(job, 'Preparing the plots');
    if (plotsJob === job) plotsJob = null;
    if (result && loaded === forData) options.onPlots(result.plots, forData);
  }

  async function startLoad(withSpec: ColumnSpec | null): Promise<void> {
    if (!source) return;
    cancelAll();
    clearResults();
    const current = source;
    summary.textContent = '';
    const job = client.load(current.data, {
      onRefused: mode(),
      defaults: { sequence: sequence.value as EulerSequence, units: units.get() },
      ...(withSpec && layout ? { spec: withSpec, layout } : {}),
      onProgress: showProgress,
      onLayout: (message) => {
        if (source !== current) return;
        layout = message.layout;
        if (!withSpec) {
          spec = message.guess.spec;
          showGuess(message.guess);
        }
        showSpec(withSpec ?? message.guess.spec);
      },
    });
    loadJob = job;
    const message = await run(job, `Reading ${current.name}`);
    if (loadJob === job) loadJob = null;
    if (message && source === current) showLoaded(message);
  }

  async function readColumns(next: ColumnSpec): Promise<void> {
    spec = next;
    showSpec(next);
    clearResults();
    // Still reading the file: read it again with these columns.
    if (!loaded || loadJob !== null) {
      await startLoad(next);
      return;
    }
    cancelAll();
    const message = await run(client.columns(next, mode(), { onProgress: showProgress }), 'Reading the columns again');
    if (message) showLoaded(message);
  }

  const columnCount = () => layout?.columnCount ?? 0;

  function chooseColumn(slot: number, column: number): void {
    if (!spec) return;
    const columns = [...spec.columns];
    const other = columns.indexOf(column);
    // A column already used elsewhere swaps places with this one: fixing an order is one choice, not two.
    if (other >= 0 && other !== slot) columns[other] = columns[slot]!;
    columns[slot] = column;
    void readColumns({ ...spec, columns });
  }

  on(form, 'change', () => spec && void readColumns(withForm(spec, form.value as DataForm, columnCount())));
  on(time, 'change', () => spec && void readColumns(withTimeColumn(spec, time.value === 'none' ? null : Number(time.value) - 1, columnCount())));
  on(sequence, 'change', () => spec && void readColumns({ ...spec, sequence: sequence.value as EulerSequence }));
  for (const radio of units.radios) on(radio, 'change', () => spec && void readColumns({ ...spec, units: units.get() }));
  on(meaning, 'change', () => spec && void readColumns({ ...spec, matrixMeaning: meaning.value as MatrixMeaning }));
  for (const radio of refusedRadios) on(radio, 'change', () => source && void startLoad(spec));

  const load = (data: Blob | string, name: string) => {
    source = { data, name };
    layout = null;
    spec = null;
    guessNotes.replaceChildren();
    void startLoad(null);
  };
  on(file, 'change', () => {
    const chosen = file.files?.[0];
    if (chosen) load(chosen, chosen.name);
  });
  on(loadButton, 'click', () => {
    if (text.value.trim() === '') {
      failure.textContent = 'There is nothing to load: paste rows of numbers into the text box first.';
      failure.hidden = false;
      return;
    }
    load(text.value, 'the pasted text');
  });
  on(cancel, 'click', () => {
    cancelAll();
    cancelledByUser = true;
  });

  // --- Converting -----------------------------------------------------------------------------------------
  const showOutputChoices = () => {
    const f = outForm.value as DataForm;
    output.showFor(f);
    outSignsLabel.hidden = !isQuaternion(f);
    unwrapLabel.hidden = f !== 'euler';
  };
  showOutputChoices();
  on(outForm, 'change', showOutputChoices);

  const outputSpec = (): OutputSpec => ({
    form: outForm.value as DataForm,
    sequence: outSequence.value as EulerSequence,
    units: outUnits.get(),
    matrixMeaning: outMeaning.value as MatrixMeaning,
    quatSigns: outSigns.value as OutputSpec['quatSigns'],
    unwrap: unwrap.checked,
  });

  const fileName = (): string => {
    const base = (source?.name ?? 'rotations').replace(/^the pasted text$/, 'rotations').replace(/\.[^.]*$/, '');
    const o = outputSpec();
    const what = o.form === 'euler' ? `euler-${o.sequence}-${o.units}` : o.form === 'axisAngle' ? `axisAngle-${o.units}` : o.form;
    return `${base}-${what}.csv`;
  };

  on(download, 'click', () => {
    void (async () => {
      convertStatus.textContent = '';
      clearResults();
      const name = fileName();
      const result = await run(client.convert(outputSpec(), { onProgress: showProgress }), 'Converting');
      if (!result) return;
      if (downloadUrl) URL.revokeObjectURL(downloadUrl);
      downloadUrl = URL.createObjectURL(result.csv);
      const link = element('a', { href: downloadUrl, download: name, class: 'visually-hidden' }, name);
      root.append(link);
      link.click();
      link.remove();
      const lock = result.gimbalLockRows > 0 ? ` ${grouped.format(result.gimbalLockRows)} rows are at gimbal lock: their first angle is 0 there.` : '';
      convertStatus.textContent = `${grouped.format(result.rowCount)} rows converted (${rounded.format(result.byteLength / 1e6)} MB) and saved as ${name}.${lock}`;
    })();
  });

  // The plots follow the panel's sequence and units.
  let plotted = `${initial.eulerSequence} ${initial.units}`;
  const unsubscribe = conventions.listen((c) => {
    const now = `${c.eulerSequence} ${c.units}`;
    if (now === plotted) return;
    plotted = now;
    void requestPlots();
  });

  return {
    load,
    dispose() {
      disposed = true;
      unsubscribe();
      cancelAll();
      controller.abort();
      if (downloadUrl) URL.revokeObjectURL(downloadUrl);
      root.replaceChildren();
    },
  };
}
