/**
 * The teaching tools under the cube: Undo and Redo, Play and Euler steps, what the view shows besides the cube, and
 * an exercise's distance to its target. Wires them to the stores and to the view.
 */

import type { History } from '../history';
import type { EulerSequence, Quat } from '../math';
import type { ConventionsStore, RotationStore, Store } from '../store';
import { element } from './dom';
import { connectExerciseStatus, type Exercise } from './exercise';
import { connectHistoryControls, createHistoryButtons } from './historyControls';
import { connectMotion, createMotionControls, type MotionView } from './motion';
import { connectShowCheckboxes, type ShowOptions } from './showOptions';

/** What the view draws besides the cube (implemented by the cube view). */
export interface ViewOverlays {
  /** The drawn rotation's axis through the cube, and its angle as an arc. */
  readonly rotationAxis: boolean;
  /** The cube's own axes x′, y′, z′. */
  readonly bodyAxes: boolean;
  /** Three nested gimbal rings for this sequence, turned as the drawn rotation's Euler angles say. */
  readonly gimbal?: EulerSequence;
  /** The target of an exercise, drawn as a translucent ghost cube. */
  readonly target?: Quat;
}

export interface TeachingView extends MotionView {
  setOverlays(overlays: ViewOverlays): void;
}

export interface TeachingOptions {
  /** Where the toolbar goes; omit for none (a cube alone still shows the overlays). */
  readonly toolsRoot?: HTMLElement;
  readonly viewRoot: HTMLElement;
  readonly keyRoot: Document | ShadowRoot;
  readonly readonly: boolean;
  readonly announce: (text: string) => void;
  /** Told when an animation starts and ends. */
  readonly onActivity?: (active: boolean) => void;
  /** Called each time the rotation comes within an exercise's tolerance of its target, with the distance. */
  readonly onTargetMatch?: (distanceDeg: number) => void;
}

export function connectTeaching(
  view: TeachingView,
  stores: {
    readonly rotation: RotationStore;
    readonly conventions: ConventionsStore;
    readonly history: History;
    readonly show: Store<ShowOptions>;
    readonly exercise: Store<Exercise>;
  },
  options: TeachingOptions,
): () => void {
  const { rotation, conventions, history, show, exercise } = stores;
  const disposers: (() => void)[] = [];

  const overlays = () => {
    const s = show.get();
    const target = exercise.get().target;
    view.setOverlays({
      rotationAxis: s.axis,
      bodyAxes: s.bodyAxes,
      ...(s.gimbal ? { gimbal: conventions.get().eulerSequence } : {}),
      ...(target ? { target } : {}),
    });
  };
  overlays();
  disposers.push(show.listen(overlays), conventions.listen(overlays), exercise.listen(overlays));

  // The exercise's status: under the tools, or (a cube alone) for screen readers only.
  const exerciseRoot = element('div', { class: options.toolsRoot ? 'exercise-root' : 'visually-hidden' });
  if (options.toolsRoot) {
    const root = options.toolsRoot;
    const historyButtons = createHistoryButtons();
    const motion = createMotionControls();
    const showRoot = element('div', { class: 'show-root' });
    const buttons = element('div', { class: 'form-actions tools-buttons' });
    if (!options.readonly) buttons.append(historyButtons.undo, historyButtons.redo);
    buttons.append(motion.play, motion.steps);
    root.replaceChildren(element('div', { class: 'tools', role: 'group', 'aria-label': 'Motion and history' }, buttons, motion.stepper, showRoot), exerciseRoot);
    if (!options.readonly) disposers.push(connectHistoryControls(historyButtons, history, options.keyRoot));
    disposers.push(
      connectMotion(motion, rotation, conventions, view, {
        keyRoot: options.keyRoot,
        ...(options.onActivity ? { onActivity: options.onActivity } : {}),
      }),
      connectShowCheckboxes(showRoot, show),
      () => root.replaceChildren(),
    );
  } else {
    options.viewRoot.append(exerciseRoot);
    disposers.push(() => exerciseRoot.remove());
  }
  disposers.push(
    connectExerciseStatus(exerciseRoot, rotation, exercise, {
      viewRoot: options.viewRoot,
      announce: options.announce,
      ...(options.onTargetMatch ? { onMatch: options.onTargetMatch } : {}),
    }),
  );
  return () => [...disposers].reverse().forEach((dispose) => dispose());
}
