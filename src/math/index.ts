/**
 * The public contract of the rotation math core. Conventions: see ./types.ts.
 * Pure functions of float64 numbers; every exported function either returns a correct result or throws a RangeError
 * whose message says, in plain words, what is wrong with the input.
 */

export * from './types';
export { arcballPoint, arcballRotation } from './arcball';
export { DEFAULT_AXIS, axisAngleToMatrix, axisAngleToQuat, matrixToAxisAngle, quatToAxisAngle } from './axisAngle';
export {
  eulerSequenceToMatrix,
  eulerSequenceToQuat,
  eulerToMatrix,
  eulerToQuat,
  gimbalLockCombination,
  matrixToEuler,
  matrixToEulerSequence,
  quatToEuler,
  quatToEulerSequence,
  type EulerSequenceSolutions,
  type GimbalLockCombination,
} from './euler';
export {
  EULER_SEQUENCES,
  counterpartSequence,
  describeEulerSequence,
  parseEulerSequence,
  type Axis,
  type EulerSequenceDescription,
} from './eulerSequence';
export { matMultiply, matTranspose, matVec, matrixToQuat, nearestRotation } from './matrix';
export { eulerStageAt, eulerStages, quatSlerp, type EulerStages, type EulerTurn } from './motion';
export {
  quatAngleBetween,
  quatCanonical,
  quatConjugate,
  quatMultiply,
  quatNorm,
  quatNormalize,
  quatToMatrix,
} from './quaternion';
export {
  axisAngleToRotationVector,
  quatToRotationVector,
  rotationVectorToMatrix,
  rotationVectorToQuat,
} from './rotationVector';
export { requireRotation } from './validate';
