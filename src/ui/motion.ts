/**
 * Seeing the motion, not only the end state: "Play" turns the cube from the identity to the current rotation along
 * the shortest path (slerp, constant angular speed), with the axis and the swept angle drawn; "Euler steps" shows
 * the three turns of the current Euler sequence one after another. Animations only change what the view draws,
 * never the store; they can be cancelled (the button again, or Escape), stop when the rotation changes, and report
 * start and end. With prefers-reduced-motion they jump to each end state (Euler steps still go step by step).
 */

import { eulerStageAt, eulerStages, quatSlerp, quatToAxisAngle, quatToEulerSequence, IDENTITY_QUAT, type EulerStages, type Quat, type Vec3 } from '../math';
import type { ConventionsStore, RotationStore } from '../store';
import { angleText, eulerAngleNames, eulerAxisNames } from '../text/eulerForm';
import { element } from './dom';

/** What an animation draws instead of the store's rotation (implemented by the cube view). */
export interface MotionView {
  /** Draws `q` instead of the store's rotation, or the store's again (undefined); `animating` while it moves. */
  show(q: Quat | undefined, animating: boolean): void;
  /** The axis turned about, through the cube, and the angle swept so far as an arc; undefined: none. */
  setTurn(turn: MotionTurn | undefined): void;
}

export interface MotionTurn {
  /** Unit axis, world coordinates. */
  readonly axis: Vec3;
  /** The angle swept so far (signed, radians), drawn as an arc from where the turn started. */
  readonly sweptRad: number;
  /** 'rotation': the whole rotation's axis (Play); 'world' / 'body': an Euler step about a fixed or a turned axis. */
  readonly kind: 'rotation' | 'world' | 'body';
}

/** Play takes about this long for any angle (so the angular speed is constant within a play). */
export const PLAY_MS = 1500;
/** One Euler step's turn. */
export const STEP_MS = 1000;
/** With reduced motion, Play steps holds each stage this long. */
export const STEP_HOLD_MS = 1000;

export interface Animation {
  cancel(): void;
}

/**
 * Calls frame(t) for t from 0 to 1 over `durationMs`, once per animation frame (t = 1 at the last), then onEnd.
 * With `jump`, goes straight to frame(1). cancel() stops it without the last frame (onEnd(false)).
 */
export function animate(durationMs: number, frame: (t: number) => void, onEnd: (finished: boolean) => void, jump = false): Animation {
  let id = 0;
  let done = false;
  const finish = (finished: boolean) => {
    if (done) return;
    done = true;
    cancelAnimationFrame(id);
    onEnd(finished);
  };
  if (jump) {
    frame(1);
    finish(true);
    return { cancel: () => finish(false) };
  }
  let start: number | undefined;
  const tick = (now: number) => {
    start ??= now;
    const t = Math.min(1, (now - start) / durationMs);
    frame(t);
    if (t >= 1) finish(true);
    else id = requestAnimationFrame(tick);
  };
  frame(0);
  id = requestAnimationFrame(tick);
  return { cancel: () => finish(false) };
}

export interface MotionOptions {
  /** Told when an animation starts and ends (finished or cancelled). */
  readonly onActivity?: (active: boolean) => void;
  /** Where Escape stops an animation (the page, or an element's shadow root). */
  readonly keyRoot: Document | ShadowRoot;
}

export interface MotionControls {
  readonly play: HTMLButtonElement;
  readonly steps: HTMLButtonElement;
  /** The step-through: Previous step, Next step, Play steps and the caption (hidden until "Euler steps"). */
  readonly stepper: HTMLElement;
}

const reducedMotion = () => matchMedia('(prefers-reduced-motion: reduce)').matches;

export function createMotionControls(): MotionControls {
  const play = element('button', { type: 'button', class: 'secondary', 'aria-pressed': 'false' }, 'Play');
  const steps = element('button', { type: 'button', class: 'secondary', 'aria-expanded': 'false' }, 'Euler steps');
  const stepper = element('div', { class: 'stepper', role: 'group', 'aria-label': 'Euler steps' });
  stepper.hidden = true;
  return { play, steps, stepper };
}

export function connectMotion(
  controls: MotionControls,
  store: RotationStore,
  conventions: ConventionsStore,
  view: MotionView,
  { onActivity, keyRoot }: MotionOptions,
): () => void {
  const controller = new AbortController();
  const { signal } = controller;
  const previous = element('button', { type: 'button', class: 'secondary' }, 'Previous step');
  const next = element('button', { type: 'button', class: 'secondary' }, 'Next step');
  const playSteps = element('button', { type: 'button', class: 'secondary' }, 'Play steps');
  const close = element('button', { type: 'button', class: 'secondary' }, 'Close steps');
  const caption = element('p', { class: 'step-caption', role: 'status' });
  controls.stepper.replaceChildren(element('div', { class: 'form-actions' }, previous, next, playSteps, close), caption);

  let running: Animation | undefined;
  let holdTimer: ReturnType<typeof setTimeout> | undefined;
  let playing = false;
  /** The open step-through: its stages and the stage shown. */
  let stepping: { stages: EulerStages; stage: number } | undefined;

  const setActive = (active: boolean) => onActivity?.(active);
  const stop = () => running?.cancel();

  const run = (durationMs: number, frame: (t: number) => void, then: (finished: boolean) => void, jump = false) => {
    stop();
    setActive(true);
    running = animate(durationMs, frame, (finished) => {
      running = undefined;
      setActive(false);
      then(finished);
    }, jump);
  };

  // --- Play --------------------------------------------------------------------------------------------------
  const endPlay = () => {
    playing = false;
    controls.play.setAttribute('aria-pressed', 'false');
    view.setTurn(undefined);
    view.show(undefined, false);
  };
  const startPlay = () => {
    closeSteps();
    const q = store.get();
    const { axis, angle } = quatToAxisAngle(q);
    playing = true;
    controls.play.setAttribute('aria-pressed', 'true');
    run(
      PLAY_MS,
      (t) => {
        view.show(quatSlerp(IDENTITY_QUAT, q, t), true);
        view.setTurn({ axis, sweptRad: t * angle, kind: 'rotation' });
      },
      endPlay,
      reducedMotion(),
    );
  };
  controls.play.addEventListener('click', () => (playing ? stop() : startPlay()), { signal });
  // At the identity there is no motion to play.
  const enablePlay = () => {
    const q = store.get();
    controls.play.disabled = q[0] === 1 && q[1] === 0 && q[2] === 0 && q[3] === 0;
  };

  // --- Euler steps -------------------------------------------------------------------------------------------
  const describeStep = (s: { stages: EulerStages; stage: number }) => {
    const c = conventions.get();
    if (s.stage === 0) return `Stage 0 of 3: no turn yet (the identity). Next step turns by the first angle.`;
    const k = s.stage - 1;
    const turn = s.stages.turns[k]!;
    const names = eulerAngleNames(c.eulerSequence);
    const axes = eulerAxisNames(c.eulerSequence);
    const frame = turn.frame === 'world' ? 'fixed axis' : 'the cube’s turned axis';
    return `Step ${s.stage} of 3: ${names[k]} = ${angleText(turn.angleRad, c)} about ${axes[k]} (${frame})${s.stage === 3 ? ': this is the rotation.' : '.'}`;
  };
  const showStage = (animating: boolean) => {
    if (!stepping) return;
    const { stages, stage } = stepping;
    view.show(stages.stages[stage as 0 | 1 | 2 | 3], animating);
    const turn = stage > 0 ? stages.turns[stage - 1]! : undefined;
    view.setTurn(turn ? { axis: turn.axis, sweptRad: turn.angleRad, kind: turn.frame } : undefined);
    caption.textContent = describeStep(stepping);
    previous.disabled = stage === 0;
    next.disabled = stage === 3;
  };
  /** Turns from the shown stage to the next; then `then`. */
  const stepForward = (then: () => void = () => {}) => {
    if (!stepping || stepping.stage >= 3) return;
    const s = stepping;
    const k = s.stage as 0 | 1 | 2;
    const turn = s.stages.turns[k];
    s.stage = k + 1;
    caption.textContent = describeStep(s);
    // Reduced motion: no turning, straight to the next stage (still one step at a time).
    run(
      STEP_MS,
      (t) => {
        view.show(eulerStageAt(s.stages, k, t), true);
        view.setTurn({ axis: turn.axis, sweptRad: t * turn.angleRad, kind: turn.frame });
      },
      (finished) => {
        if (stepping !== s) return;
        showStage(false); // cancelled mid-turn too: the stage it was going to
        if (finished) then();
      },
      reducedMotion(),
    );
  };
  const openSteps = () => {
    stop();
    const c = conventions.get();
    const angles = quatToEulerSequence(store.get(), c.eulerSequence).solutions[0];
    stepping = { stages: eulerStages(angles, c.eulerSequence), stage: 0 };
    controls.stepper.hidden = false;
    controls.steps.setAttribute('aria-expanded', 'true');
    showStage(false);
  };
  function closeSteps() {
    if (!stepping) return;
    clearTimeout(holdTimer);
    stop();
    stepping = undefined;
    controls.stepper.hidden = true;
    controls.steps.setAttribute('aria-expanded', 'false');
    view.setTurn(undefined);
    view.show(undefined, false);
  }
  controls.steps.addEventListener('click', () => (stepping ? closeSteps() : openSteps()), { signal });
  next.addEventListener('click', () => stepForward(), { signal });
  previous.addEventListener(
    'click',
    () => {
      if (!stepping || stepping.stage === 0) return;
      stop();
      stepping.stage--;
      showStage(false);
    },
    { signal },
  );
  const playAll = () => {
    if (!stepping) return;
    if (stepping.stage === 3) {
      stepping.stage = 0;
      showStage(false);
    }
    const onward = () => {
      if (!stepping || stepping.stage >= 3) return;
      // With reduced motion, each stage is held a moment, so the steps are still seen one by one.
      if (reducedMotion()) holdTimer = setTimeout(() => stepForward(onward), STEP_HOLD_MS);
      else stepForward(onward);
    };
    stepForward(onward);
  };
  playSteps.addEventListener('click', playAll, { signal });
  close.addEventListener('click', closeSteps, { signal });

  keyRoot.addEventListener(
    'keydown',
    (event) => {
      if ((event as KeyboardEvent).key !== 'Escape' || (!running && !stepping)) return;
      clearTimeout(holdTimer);
      if (running) stop();
      else closeSteps();
    },
    { signal },
  );
  // A new rotation (a drag, a key, an Apply, an Undo) makes what is played or stepped through out of date, and the
  // cube must show it at once.
  const unsubscribers = [
    store.listen(() => {
      if (playing) stop();
      if (stepping) closeSteps();
      enablePlay();
    }),
    conventions.listen(() => {
      if (stepping) openSteps();
    }),
  ];

  enablePlay();
  return () => {
    clearTimeout(holdTimer);
    unsubscribers.forEach((unsubscribe) => unsubscribe());
    controller.abort();
    stop();
    closeSteps();
  };
}
