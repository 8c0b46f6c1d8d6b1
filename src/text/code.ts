/**
 * The rotation as code for the libraries people use, each in that library's own convention, stated in a comment,
 * with shortest round-trip numbers (bit-exact). Where the library has the panel's Euler sequence, the snippet uses
 * it; otherwise its quaternion or matrix. Every snippet runs as it is.
 */

import { counterpartSequence, describeEulerSequence, quatToEulerSequence, quatToMatrix, type EulerSequence, type Quat, type Vec3 } from '../math';
import { fromRadians, type Conventions } from './conventions';
import { eulerAngleNames, eulerEquation } from './eulerForm';
import { formatExact } from './numbers';

export type CodeTarget = 'scipy' | 'numpy' | 'matlab' | 'threejs' | 'glmatrix' | 'eigen' | 'ros2' | 'unity';

export const CODE_TARGETS: readonly { readonly value: CodeTarget; readonly label: string }[] = [
  { value: 'scipy', label: 'SciPy (Python)' },
  { value: 'numpy', label: 'NumPy: the matrix (Python)' },
  { value: 'matlab', label: 'MATLAB' },
  { value: 'threejs', label: 'three.js (JavaScript)' },
  { value: 'glmatrix', label: 'gl-matrix (JavaScript)' },
  { value: 'eigen', label: 'Eigen (C++)' },
  { value: 'ros2', label: 'ROS 2: geometry_msgs/msg/Quaternion (Python)' },
  { value: 'unity', label: 'Unity (C#)' },
];

const n = formatExact;
const list = (values: readonly number[]) => values.map(n).join(', ');

interface Rotation {
  /** Unit, w ≥ 0. */
  readonly q: Quat;
  readonly sequence: EulerSequence;
  /** The panel's first Euler solution, radians, in letter order. */
  readonly anglesRad: Vec3;
  readonly c: Conventions;
}

/**
 * The Tait–Bryan sequence as an intrinsic order string, for libraries that take only intrinsic Tait–Bryan orders
 * with the angles given per axis (three.js Euler, gl-matrix fromEuler): extrinsic 'abc' [α, β, γ] is intrinsic
 * 'CBA' [γ, β, α]. Returns the order and the angle about x, y and z; undefined for proper Euler sequences.
 */
function intrinsicTaitBryan({ sequence, anglesRad }: Rotation): { order: string; byAxis: Vec3 } | undefined {
  const { axes, intrinsic, proper } = describeEulerSequence(sequence);
  if (proper) return undefined;
  const byAxis = [0, 0, 0];
  axes.forEach((axis, i) => (byAxis[axis] = anglesRad[i]!));
  return { order: intrinsic ? sequence : counterpartSequence(sequence), byAxis: byAxis as unknown as Vec3 };
}

function anglesComment({ sequence, anglesRad, c }: Rotation, lead: string): string {
  const names = eulerAngleNames(sequence);
  const shown = anglesRad.map((a, i) => `${names[i]} = ${n(fromRadians(a, c.units))}${c.units === 'deg' ? '°' : ' rad'}`);
  const { intrinsic } = describeEulerSequence(sequence);
  return `${lead} Euler '${sequence}' (${intrinsic ? 'intrinsic' : 'extrinsic'}, ${eulerEquation(sequence)}): ${shown.join(', ')}`;
}

const matrixRows = (q: Quat) => {
  const m = quatToMatrix(q);
  return [m.slice(0, 3), m.slice(3, 6), m.slice(6, 9)] as const;
};

const SNIPPETS: Readonly<Record<CodeTarget, (r: Rotation) => string>> = {
  scipy(r) {
    const degrees = r.c.units === 'deg';
    const angles = degrees ? r.anglesRad.map((a) => fromRadians(a, 'deg')) : r.anglesRad;
    const [w, x, y, z] = r.q;
    return [
      '# SciPy (1.2 and later): from_euler takes one letter per angle, lowercase = extrinsic (fixed axes),',
      '# uppercase = intrinsic (turned axes); from_quat takes x, y, z, w (scalar last), as_quat gives it back so.',
      'from scipy.spatial.transform import Rotation',
      `r = Rotation.from_euler('${r.sequence}', [${list(angles)}]${degrees ? ', degrees=True' : ''})`,
      `same = Rotation.from_quat([${list([x, y, z, w])}])  # x, y, z, w`,
      'print(r.as_quat())  # x, y, z, w',
    ].join('\n');
  },
  numpy(r) {
    const rows = matrixRows(r.q);
    const passive = r.c.matrixMeaning === 'passive';
    return [
      '# NumPy: R is the active rotation matrix, row-major: it turns column vectors, v_turned = R @ v.',
      ...(passive ? ['# The DCM (passive, frame transformation) is its transpose, R.T.'] : []),
      'import numpy as np',
      `R = np.array([${rows.map((row) => `[${list(row)}]`).join(',\n              ')}])`,
      ...(passive ? ['dcm = R.T'] : []),
    ].join('\n');
  },
  matlab(r) {
    const rows = matrixRows(r.q);
    const { intrinsic } = describeEulerSequence(r.sequence);
    const upper = r.sequence.toUpperCase();
    const order = intrinsic ? upper : [...upper].reverse().join('');
    const angles = intrinsic ? r.anglesRad : [...r.anglesRad].reverse();
    return [
      "% MATLAB: R is the active rotation matrix (v_turned = R*v); q is scalar first, [w x y z], as quaternion() and",
      "% quat2rotm take it. angle2dcm and quat2dcm (Aerospace Toolbox) give the passive DCM, R'.",
      `R = [${rows.map((row) => row.map(n).join(' ')).join('; ...\n     ')}];`,
      `q = [${r.q.map(n).join(' ')}];  % w x y z`,
      `% The same with the Robotics System Toolbox (intrinsic, radians): R = eul2rotm([${angles.map(n).join(' ')}], '${order}');`,
    ].join('\n');
  },
  threejs(r) {
    const [w, x, y, z] = r.q;
    const euler = intrinsicTaitBryan(r);
    return [
      "import * as THREE from 'three';",
      '// three.js: Quaternion(x, y, z, w), scalar last; Euler(x, y, z, order) takes the angle about each axis in radians,',
      '// applied intrinsically in the order of the letters.',
      `const q = new THREE.Quaternion(${list([x, y, z, w])});`,
      ...(euler
        ? [`const e = new THREE.Euler(${list(euler.byAxis)}, '${euler.order}'); // ${anglesComment(r, 'the panel\'s')}`]
        : [`// three.js Euler has no proper Euler orders such as '${r.sequence}': use the quaternion.`]),
    ].join('\n');
  },
  glmatrix(r) {
    const [w, x, y, z] = r.q;
    const euler = intrinsicTaitBryan(r);
    const degrees = euler?.byAxis.map((a) => fromRadians(a, 'deg'));
    return [
      "import { glMatrix, quat } from 'gl-matrix';",
      '// gl-matrix: quat is [x, y, z, w], scalar last. Float64 arrays: the default Float32Array cannot hold a rotation',
      '// to 1e-15. quat.fromEuler takes degrees about x, y, z, applied intrinsically in the order of the letters.',
      'glMatrix.setMatrixArrayType(Array);',
      `const q = quat.fromValues(${list([x, y, z, w])});`,
      ...(euler && degrees
        ? [`const e = quat.fromEuler(quat.create(), ${list(degrees)}, '${euler.order.toLowerCase()}');`]
        : [`// gl-matrix quat.fromEuler has no proper Euler orders such as '${r.sequence}': use the quaternion.`]),
    ].join('\n');
  },
  eigen(r) {
    const [w, x, y, z] = r.q;
    const { axes, intrinsic } = describeEulerSequence(r.sequence);
    const unit = ['UnitX()', 'UnitY()', 'UnitZ()'];
    const factors = [0, 1, 2].map((i) => `Eigen::AngleAxisd(${n(r.anglesRad[i]!)}, Eigen::Vector3d::${unit[axes[i]!]})`);
    // Intrinsic 'ABC' is R_A(α)·R_B(β)·R_C(γ); extrinsic 'abc' is R_c(γ)·R_b(β)·R_a(α).
    const product = (intrinsic ? factors : factors.reverse()).join('\n                     * ');
    return [
      '#include <Eigen/Geometry>',
      '// Eigen: the constructor Quaterniond(w, x, y, z) is scalar first (but coeffs() is x, y, z, w);',
      `// ${eulerEquation(r.sequence)} as a product of AngleAxisd, angles in radians.`,
      `Eigen::Quaterniond q(${list([w, x, y, z])});`,
      `Eigen::Quaterniond e(${product});`,
    ].join('\n');
  },
  ros2(r) {
    const [w, x, y, z] = r.q;
    return [
      '# ROS 2: geometry_msgs/msg/Quaternion has fields x, y, z, w (scalar last).',
      "# ROS roll, pitch, yaw (REP 103, tf2 setRPY) are about the fixed axes x, y, z: Euler 'xyz' extrinsic.",
      'from geometry_msgs.msg import Quaternion',
      `q = Quaternion(x=${n(x)}, y=${n(y)}, z=${n(z)}, w=${n(w)})`,
    ].join('\n');
  },
  unity(r) {
    const [w, x, y, z] = r.q;
    const f = (v: number) => `${n(v)}f`;
    return [
      '// Unity: new Quaternion(x, y, z, w), scalar last, stored as float (about 7 digits: it cannot hold 1e-15).',
      "// Unity's axes are left-handed; these are the same numbers. Quaternion.Euler(x, y, z) applies z, then x,",
      "// then y about the fixed axes (Euler 'zxy' extrinsic here).",
      `var q = new Quaternion(${[x, y, z, w].map(f).join(', ')});`,
    ].join('\n');
  },
};

/** The current rotation as code for `target`, in the panel's conventions (sequence, units, matrix meaning). */
export function rotationAsCode(target: CodeTarget, q: Quat, c: Conventions): string {
  const anglesRad = quatToEulerSequence(q, c.eulerSequence).solutions[0];
  return SNIPPETS[target]({ q, sequence: c.eulerSequence, anglesRad, c });
}
