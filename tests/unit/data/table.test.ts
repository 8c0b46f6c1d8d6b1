/**
 * Specification of reading text tables (src/data/layout.ts, src/data/table.ts), on hand-written files: separators,
 * headers (quoted, or in a comment), comments, blank lines, CRLF, a BOM, and bad rows with their line numbers.
 */

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { scanLayout, splitFields, type TableLayout } from '../../../src/data/layout';
import { MAX_LISTED_REFUSALS, createTableReader, readTable, type NumberTable } from '../../../src/data/table';

fc.configureGlobal({ seed: 0x5eed_7ab1, numRuns: 300 });

/** Layout and table of a whole text, refusing in 'skip' mode. */
function parse(text: string): { layout: TableLayout; table: NumberTable } {
  const { layout } = scanLayout(text, true);
  return { layout, table: readTable(text, layout, { onRefused: 'skip' }) };
}

/** The table's rows as arrays. */
function rows(table: NumberTable): number[][] {
  return Array.from({ length: table.rowCount }, (_, r) => [...table.values.subarray(r * table.columnCount, (r + 1) * table.columnCount)]);
}

describe('the layout of a file', () => {
  it.each<[string, string, Partial<TableLayout>]>([
    ['a CSV header', 't,qw,qx,qy,qz\n0,1,0,0,0\n', { delimiter: ',', headerLine: 1, names: ['t', 'qw', 'qx', 'qy', 'qz'], columnCount: 5 }],
    ['no header', '1,0,0,0\n0,1,0,0\n', { delimiter: ',', headerLine: null, names: null, columnCount: 4 }],
    ['tabs', 'qw\tqx\tqy\tqz\n1\t0\t0\t0\n', { delimiter: '\t', headerLine: 1, columnCount: 4 }],
    ['spaces', '  qw   qx qy\tqz\n 1  0 0 0\n', { delimiter: ' ', headerLine: 1, names: ['qw', 'qx', 'qy', 'qz'], columnCount: 4 }],
    ['comments and blank lines first', '# exported by a robot\n\n# second comment\nroll,pitch,yaw\n10,20,30\n', { headerLine: 4, names: ['roll', 'pitch', 'yaw'] }],
    ['a header in the comment before the rows (TUM)', '# timestamp tx ty tz qx qy qz qw\n1.0 0 0 0 0 0 0 1\n', { delimiter: ' ', headerLine: null, names: ['timestamp', 'tx', 'ty', 'tz', 'qx', 'qy', 'qz', 'qw'], columnCount: 8 }],
    ['a comment of another width is not a header', '# written 2026-12-14\n1,0,0,0\n', { names: null, columnCount: 4 }],
    ['quoted header names', '"time (s)","q w","q,x","say ""y"""\n0,1,0,0\n', { delimiter: ',', names: ['time (s)', 'q w', 'q,x', 'say "y"'], columnCount: 4 }],
    ['CRLF', 'qw,qx,qy,qz\r\n1,0,0,0\r\n', { headerLine: 1, names: ['qw', 'qx', 'qy', 'qz'], columnCount: 4 }],
    ['a BOM', '\uFEFFqw,qx,qy,qz\n1,0,0,0\n', { names: ['qw', 'qx', 'qy', 'qz'] }],
    ['commas around spaces', ' 1 , 0 , 0 , 0\n', { delimiter: ',', columnCount: 4 }],
  ])('%s', (_, text, expected) => {
    expect(scanLayout(text, true).layout).toMatchObject(expected);
  });

  it('samples the first rows that are all numbers', () => {
    const { sample, sampleRows } = scanLayout('a,b\n1,2\nx,3\n4,5\n', true);
    expect(sampleRows).toBe(2);
    expect([...sample]).toEqual([1, 2, 4, 5]);
  });

  it('leaves out the last line of a head that is not the whole text (it may be cut)', () => {
    expect(scanLayout('1,2,3\n4,5', false).sampleRows).toBe(1);
    expect(scanLayout('1,2,3\n4,5,6', true).sampleRows).toBe(2);
  });

  it.each<[string, string, RegExp]>([
    ['empty text', '', /no rows of numbers/],
    ['only comments and blank lines', '# nothing\n\n   \n#\n', /no rows of numbers/],
    ['a header and nothing else', 'qw,qx,qy,qz\n', /header row, but no rows of numbers/],
    ['lines ending in CR alone', 'qw,qx,qy,qz\r1,0,0,0\r0,1,0,0\r', /carriage return alone/],
  ])('refuses %s with a RangeError that says why', (_, text, message) => {
    expect(() => scanLayout(text, true)).toThrow(RangeError);
    expect(() => scanLayout(text, true)).toThrow(message);
  });

  it.each<[string, ',' | '\t' | ' ', string[]]>([
    ['a, b ,c', ',', ['a', 'b', 'c']],
    ['a,,c,', ',', ['a', '', 'c', '']],
    ['"a,b" , "c""d"', ',', ['a,b', 'c"d']],
    [' a \t b\t', '\t', ['a', 'b', '']],
    ['  a   b \t c  ', ' ', ['a', 'b', 'c']],
    ['"roll (deg)" yaw', ' ', ['roll (deg)', 'yaw']],
  ])('splits %j at %j', (line, delimiter, fields) => {
    expect(splitFields(line, delimiter)).toEqual(fields);
  });
});

describe('reading the rows', () => {
  it('reads every row of numbers, with the line number of each', () => {
    const { table } = parse('# comment\nt,qw,qx,qy,qz\n0,1,0,0,0\n\n0.5,0.5,0.5,0.5,0.5 # half turn\n1,0,0,0,1');
    expect(rows(table)).toEqual([
      [0, 1, 0, 0, 0],
      [0.5, 0.5, 0.5, 0.5, 0.5],
      [1, 0, 0, 0, 1],
    ]);
    expect([...table.lines]).toEqual([3, 5, 6]);
    expect(table.lineCount).toBe(6);
    expect(table.refusedCount).toBe(0);
  });

  it.each<[string, string]>([
    ['CRLF', 'qw,qx,qy,qz\r\n1,0,0,0\r\n\r\n0,1,0,0\r\n'],
    ['a BOM', '\uFEFFqw,qx,qy,qz\n1,0,0,0\n\n0,1,0,0\n'],
    ['tabs', 'qw\tqx\tqy\tqz\n1\t0\t0\t0\n\n0\t1\t0\t0\n'],
    ['spaces', 'qw qx qy qz\n  1   0 0 0  \n\n0\t1 0    0\n'],
    ['spaces around commas', 'qw , qx , qy , qz\n 1 , 0 , 0 , 0 \n\n0,1 ,0, 0\n'],
    ['quoted numbers', 'qw,qx,qy,qz\n"1","0","0","0"\n\n0,"1",0,0\n'],
    ['a comment line between rows', 'qw,qx,qy,qz\n1,0,0,0\n# between\n0,1,0,0\n'],
  ])('reads the same numbers with %s', (_, text) => {
    const { table } = parse(text);
    expect(rows(table)).toEqual([
      [1, 0, 0, 0],
      [0, 1, 0, 0],
    ]);
    expect([...table.lines]).toEqual([2, 4]);
  });

  it('reads every number exactly (the same float64 as Number())', () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(fc.double({ noNaN: true, noDefaultInfinity: true }), fc.double({ noNaN: true, noDefaultInfinity: true })), { minLength: 1, maxLength: 30 }), (pairs) => {
        const text = `a,b\n${pairs.map(([a, b]) => `${a.toPrecision(17)},${String(b)}`).join('\n')}\n`;
        const { table } = parse(text);
        const expected = pairs.map(([a, b]) => [Number(a.toPrecision(17)), Number(String(b))]);
        return rows(table).every((row, r) => Object.is(row[0], expected[r]![0]) && Object.is(row[1], expected[r]![1]));
      }),
    );
  });

  it('reads the same table however the bytes are split into chunks', () => {
    const text = '\uFEFF# c\r\nt,qw,qx,qy,qz\r\n0,1,0,0,0\r\n1,0.5,0.5,0.5,0.5\r\nbad\r\n2,0,0,0,1';
    const bytes = new TextEncoder().encode(text);
    const { layout } = scanLayout(text, true);
    const whole = readTable(bytes, layout, { onRefused: 'skip' });
    fc.assert(
      fc.property(fc.uniqueArray(fc.integer({ min: 1, max: bytes.length - 1 }), { maxLength: 12 }), (cuts) => {
        const reader = createTableReader(layout, { onRefused: 'skip', expectedRows: 1 });
        const at = [0, ...cuts.sort((a, b) => a - b), bytes.length];
        for (let i = 0; i + 1 < at.length; i++) reader.push(bytes.subarray(at[i]!, at[i + 1]!));
        const table = reader.finish();
        expect(rows(table)).toEqual(rows(whole));
        expect([...table.lines]).toEqual([...whole.lines]);
        expect(table.refused).toEqual(whole.refused);
      }),
    );
  });

  it('grows past its first guess of the row count', () => {
    const text = Array.from({ length: 5000 }, (_, i) => `${i},${-i}`).join('\n');
    const { layout } = scanLayout(text, true);
    const table = readTable(text, layout, { onRefused: 'skip', expectedRows: 10 });
    expect(table.rowCount).toBe(5000);
    expect(table.values[2 * 4999]).toBe(4999);
    expect(table.values[2 * 4999 + 1]).toBe(-4999);
  });
});

describe('rows that cannot be read', () => {
  const file = [
    't,qw,qx,qy,qz', // 1
    '0,1,0,0,0', // 2
    '1,1,0,0', // 3: one value short
    '2,0.5,0.5,0.5,0.5,7', // 4: one too many
    '3,abc,0,0,0', // 5
    '4,1,,0,0', // 6
    '5,1e400,0,0,0', // 7
    '6,0,1,0,0', // 8
    '7,"0,5",0,0,0', // 9: a decimal comma, quoted
    '8,\u22121,0,0,0', // 10: a Unicode minus, as parseNumber takes it
    '9,1,0,0,0', // 11
  ].join('\n');

  it('lists each with its line number and the reason, and counts them', () => {
    const { table } = parse(file);
    expect(table.refused).toEqual([
      { line: 3, reason: 'This row has 4 values, but the header names 5.' },
      { line: 4, reason: 'This row has 6 values, but the header names 5 (a comma always separates numbers: write decimals with a point, like 0.5).' },
      { line: 5, reason: 'Column 2 (qw) is "abc", which is not a number. Use digits, a point and an optional exponent, like -0.5 or 1e-3.' },
      { line: 6, reason: 'Column 3 (qx) is empty.' },
      { line: 7, reason: 'Column 2 (qw) is too large: it must be a finite number.' },
      { line: 9, reason: 'Column 2 (qw) is "0,5", which is not a number. Use digits, a point and an optional exponent, like -0.5 or 1e-3.' },
    ]);
    expect(table.refusedCount).toBe(6);
    expect([...table.lines]).toEqual([2, 8, 10, 11]);
    expect(rows(table)[2]).toEqual([8, -1, 0, 0, 0]);
    expect(table.stoppedAt).toBeNull();
  });

  it("stops at the first in 'stop' mode, keeping the rows before it", () => {
    const { layout } = scanLayout(file, true);
    const table = readTable(file, layout, { onRefused: 'stop' });
    expect(table.stoppedAt).toEqual({ line: 3, reason: 'This row has 4 values, but the header names 5.' });
    expect(table.refused).toEqual([table.stoppedAt]);
    expect(table.refusedCount).toBe(1);
    expect(table.rowCount).toBe(1);
    expect(table.lineCount).toBe(3);
  });

  it('names columns by number when there is no header', () => {
    const { table } = parse('1,0,0,0\n1,0,x,0\n1,0\n');
    expect(table.refused).toEqual([
      { line: 2, reason: 'Column 3 is "x", which is not a number. Use digits, a point and an optional exponent, like -0.5 or 1e-3.' },
      { line: 3, reason: 'This row has 2 values, but the first row has 4.' },
    ]);
  });

  it(`lists the first ${MAX_LISTED_REFUSALS} and counts them all`, () => {
    const text = `a,b\n${Array.from({ length: MAX_LISTED_REFUSALS + 5 }, () => 'x,1').join('\n')}\n1,2\n`;
    const { table } = parse(text);
    expect(table.refusedCount).toBe(MAX_LISTED_REFUSALS + 5);
    expect(table.refused).toHaveLength(MAX_LISTED_REFUSALS);
    expect(table.refused[MAX_LISTED_REFUSALS - 1]!.line).toBe(MAX_LISTED_REFUSALS + 1);
    expect(rows(table)).toEqual([[1, 2]]);
  });
});
