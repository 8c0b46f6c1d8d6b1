/**
 * Specification of the column guess (src/data/guess.ts): from header names where they are clear, else from the
 * numbers; each guess with the sentence that says what it is based on.
 */

import { describe, expect, it } from 'vitest';
import { DATA_FORMS, rotationColumnNames, type ColumnSpec, type DataForm } from '../../../src/data/forms';
import { guessColumns, nameKey, type GuessDefaults } from '../../../src/data/guess';
import { scanLayout } from '../../../src/data/layout';
import { EULER_SEQUENCES } from '../../../src/math';

const DEFAULTS: GuessDefaults = { sequence: 'xyz', units: 'deg' };

/** The guess for a file: its text, as scanLayout and guessColumns see it. */
function guess(text: string, defaults = DEFAULTS) {
  const { layout, sample, sampleRows } = scanLayout(text, true);
  return guessColumns(layout, sample, sampleRows, defaults);
}

/** A file with this header and `rows` rows of `row` (numbers per column, as text). */
const file = (header: string, row: string, rows = 3): string => `${header}\n${Array(rows).fill(row).join('\n')}\n`;

type Expected = Partial<Omit<ColumnSpec, 'columns'>> & { columns: number[]; timeColumn: number | null };

describe('the guess from header names', () => {
  it.each<[string, string, Expected]>([
    ['qw,qx,qy,qz', '1,0,0,0', { form: 'quat-wxyz', columns: [0, 1, 2, 3], timeColumn: null }],
    ['w,x,y,z', '1,0,0,0', { form: 'quat-wxyz', columns: [0, 1, 2, 3], timeColumn: null }],
    ['x,y,z,w', '0,0,0,1', { form: 'quat-xyzw', columns: [0, 1, 2, 3], timeColumn: null }],
    ['t,qx,qy,qz,qw', '0,0,0,0,1', { form: 'quat-xyzw', columns: [1, 2, 3, 4], timeColumn: 0 }],
    ['time,w,x,y,z', '0,1,0,0,0', { form: 'quat-wxyz', columns: [1, 2, 3, 4], timeColumn: 0 }],
    ['qw,qx,qy,qz,timestamp', '1,0,0,0,5', { form: 'quat-wxyz', columns: [0, 1, 2, 3], timeColumn: 4 }],
    ['q0,q1,q2,q3', '1,0,0,0', { form: 'quat-wxyz', columns: [0, 1, 2, 3], timeColumn: null }],
    ['q1,q2,q3,q4', '0,0,0,1', { form: 'quat-xyzw', columns: [0, 1, 2, 3], timeColumn: null }],
    ['Quat_X,Quat_Y,Quat_Z,Quat_W', '0,0,0,1', { form: 'quat-xyzw', columns: [0, 1, 2, 3], timeColumn: null }],
    // TUM trajectories: position, then a scalar-last quaternion.
    ['timestamp tx ty tz qx qy qz qw', '1 2 3 4 0 0 0 1', { form: 'quat-xyzw', columns: [4, 5, 6, 7], timeColumn: 0 }],
    // rostopic echo -p: dotted field paths.
    ['%time,field.header.seq,field.orientation.x,field.orientation.y,field.orientation.z,field.orientation.w', '5,1,0,0,0,1', { form: 'quat-xyzw', columns: [2, 3, 4, 5], timeColumn: 0 }],
    // Position x, y, z and a quaternion qw … qz: the prefixed names win.
    ['x,y,z,qw,qx,qy,qz', '1,2,3,1,0,0,0', { form: 'quat-wxyz', columns: [3, 4, 5, 6], timeColumn: null }],
    ['roll,pitch,yaw', '10,20,30', { form: 'euler', sequence: 'xyz', columns: [0, 1, 2], timeColumn: null }],
    ['t,yaw,pitch,roll', '0,10,20,30', { form: 'euler', sequence: 'ZYX', columns: [1, 2, 3], timeColumn: 0 }],
    ['roll_deg,pitch_deg,yaw_deg', '0.1,0.2,0.3', { form: 'euler', units: 'deg', columns: [0, 1, 2], timeColumn: null }],
    ['Roll (rad),Pitch (rad),Yaw (rad)', '10,20,30', { form: 'euler', units: 'rad', columns: [0, 1, 2], timeColumn: null }],
    ['"heading [°]","pitch","roll"', '1,2,3', { form: 'euler', sequence: 'ZYX', units: 'deg', columns: [0, 1, 2], timeColumn: null }],
    ['phi,theta,psi', '10,20,30', { form: 'euler', sequence: 'xyz', columns: [0, 1, 2], timeColumn: null }],
    ['t,alpha,beta,gamma', '0,0.1,0.2,0.3', { form: 'euler', sequence: 'xyz', units: 'rad', columns: [1, 2, 3], timeColumn: 0 }],
    ['r11,r12,r13,r21,r22,r23,r31,r32,r33', '1,0,0,0,1,0,0,0,1', { form: 'matrix', matrixMeaning: 'active', columns: [0, 1, 2, 3, 4, 5, 6, 7, 8], timeColumn: null }],
    ['t,R00,R01,R02,R10,R11,R12,R20,R21,R22', '0,1,0,0,0,1,0,0,0,1', { form: 'matrix', matrixMeaning: 'active', columns: [1, 2, 3, 4, 5, 6, 7, 8, 9], timeColumn: 0 }],
    ['dcm11,dcm12,dcm13,dcm21,dcm22,dcm23,dcm31,dcm32,dcm33', '1,0,0,0,1,0,0,0,1', { form: 'matrix', matrixMeaning: 'passive', columns: [0, 1, 2, 3, 4, 5, 6, 7, 8], timeColumn: null }],
    ['rx,ry,rz', '0.1,0.2,0.3', { form: 'rotvec', columns: [0, 1, 2], timeColumn: null }],
    ['time,axis_x,axis_y,axis_z,angle_deg', '0,0,0,1,90', { form: 'axisAngle', units: 'deg', columns: [1, 2, 3, 4], timeColumn: 0 }],
  ])('%s', (header, row, expected) => {
    const result = guess(file(header, row));
    expect(result.spec).toMatchObject(expected);
    expect(result.fromNames).toBe(true);
  });

  it('says what each choice was based on', () => {
    expect(guess(file('t,qx,qy,qz,qw', '0,0,0,0,1')).notes).toEqual([
      'Time in column 1 ("t").',
      'Quaternion in columns 2–5 (named as quaternion components), x, y, z, w: scalar last.',
    ]);
    expect(guess(file('roll,pitch,yaw', '0.1,0.2,0.3')).notes).toEqual([
      "Roll, pitch, yaw in columns 1–3: about x, y, z, R = Rz(yaw)·Ry(pitch)·Rx(roll) (aerospace, ROS), which is extrinsic 'xyz' with the angles roll, pitch, yaw.",
      'Angles in radians: every one is within ±2π (a guess: choose degrees if they are degrees).',
    ]);
  });

  it('takes the units of angles from the numbers when the names do not say: beyond 2π they are degrees', () => {
    expect(guess(file('roll,pitch,yaw', '10,20,30')).spec.units).toBe('deg');
    expect(guess(file('roll,pitch,yaw', '0.1,-3.1,6.2')).spec.units).toBe('rad');
  });

  it.each<[string, string]>([
    ['qw', 'qw'],
    ['Q_W', 'qw'],
    ['field.orientation.w', 'w'],
    ['roll (deg)', 'roll'],
    ['yaw[rad]', 'yaw'],
    ['pitch_deg', 'pitch'],
    ['time [s]', 'time'],
    ['%time', 'time'],
  ])('name %j has the key %j', (name, key) => {
    expect(nameKey(name).key).toBe(key);
  });
});

describe('the guess from the numbers', () => {
  const half = Math.SQRT1_2;
  it.each<[string, string, Expected]>([
    // w first and never negative (files often keep w ≥ 0), x changes sign
    ['unit quaternions, the first column never negative', `1,0,0,0\n${half},-${half},0,0\n0.5,0.5,-0.5,0.5\n`, { form: 'quat-wxyz', columns: [0, 1, 2, 3], timeColumn: null }],
    ['unit quaternions, the last column never negative', `0,0,0,1\n-${half},0,0,${half}\n0.5,-0.5,0.5,0.5\n`, { form: 'quat-xyzw', columns: [0, 1, 2, 3], timeColumn: null }],
    ['an increasing first column and unit quaternions', `0,1,0,0,0\n0.1,${half},${half},0,0\n0.2,0,1,0,0\n`, { form: 'quat-wxyz', columns: [1, 2, 3, 4], timeColumn: 0 }],
    ['rotation matrices', '1,0,0,0,1,0,0,0,1\n0,-1,0,1,0,0,0,0,1\n', { form: 'matrix', matrixMeaning: 'active', columns: [0, 1, 2, 3, 4, 5, 6, 7, 8], timeColumn: null }],
    ['time and rotation matrices', '0,1,0,0,0,1,0,0,0,1\n1,0,-1,0,1,0,0,0,0,1\n', { form: 'matrix', columns: [1, 2, 3, 4, 5, 6, 7, 8, 9], timeColumn: 0 }],
    ['three angles in degrees', '10,20,30\n-170,5,90\n', { form: 'euler', sequence: 'xyz', units: 'deg', columns: [0, 1, 2], timeColumn: null }],
    ['time and three angles in radians', '0,0.1,0.2,0.3\n1,0.2,0.3,0.4\n', { form: 'euler', units: 'rad', columns: [1, 2, 3], timeColumn: 0 }],
    ['unit axes and an angle', '0,0,1,90\n1,0,0,45\n0.6,0.8,0,10\n', { form: 'axisAngle', units: 'deg', columns: [0, 1, 2, 3], timeColumn: null }],
    ['TUM without its comment', '0 1 2 3 0 0 0 1\n1 1 2 3 -0.6 0 0 0.8\n', { form: 'quat-xyzw', columns: [4, 5, 6, 7], timeColumn: 0 }],
  ])('%s', (_, text, expected) => {
    const result = guess(text);
    expect(result.spec).toMatchObject(expected);
    expect(result.fromNames).toBe(false);
  });

  it('uses the defaults for the sequence and says it is only a guess', () => {
    const result = guess('10,20,30\n', { sequence: 'ZXZ', units: 'deg' });
    expect(result.spec.sequence).toBe('ZXZ');
    expect(result.notes.join(' ')).toMatch(/choose the form and sequence/);
  });

  it('falls back to the first four columns as a quaternion, saying it could not tell', () => {
    const result = guess('a,b,c,d,e\n5,2,3,4,5\n3,1,4,1,5\n');
    expect(result.spec).toMatchObject({ form: 'quat-wxyz', columns: [0, 1, 2, 3], timeColumn: null });
    expect(result.notes.join(' ')).toMatch(/could not be told/);
  });
});

describe('reading back a converted file', () => {
  it.each(DATA_FORMS.flatMap((form) => [true, false].map((withTime) => [form, withTime] as [DataForm, boolean])))(
    'guesses %s (time column: %s) from the header the converter writes',
    (form, withTime) => {
      for (const sequence of form === 'euler' ? EULER_SEQUENCES : (['xyz'] as const)) {
        for (const units of ['deg', 'rad'] as const) {
          for (const matrixMeaning of form === 'matrix' ? (['active', 'passive'] as const) : (['active'] as const)) {
            const names = rotationColumnNames({ form, sequence, units, matrixMeaning });
            const header = [...(withTime ? ['t'] : []), ...names].join(',');
            const row = Array(names.length + (withTime ? 1 : 0)).fill('0.5').join(',');
            const { spec } = guess(file(header, row));
            const columns = names.map((_, i) => i + (withTime ? 1 : 0));
            expect(spec, header).toMatchObject({ form, columns, timeColumn: withTime ? 0 : null });
            if (form === 'euler') expect(spec, header).toMatchObject({ sequence, units });
            if (form === 'axisAngle') expect(spec.units, header).toBe(units);
            if (form === 'matrix') expect(spec.matrixMeaning, header).toBe(matrixMeaning);
          }
        }
      }
    },
  );
});
