/**
 * Copying text for the user. Where the page may not write the clipboard (plain-http course sites have no
 * navigator.clipboard; a browser may also refuse), the text is shown selected in a field, ready to copy by hand.
 * Never throws.
 */

export interface CopyTargets {
  /** Says what happened (a role="status" element). */
  readonly status: HTMLElement;
  /** A read-only text field, hidden until it is needed, for copying by hand. */
  readonly fallback: HTMLInputElement | HTMLTextAreaElement;
}

const COPY_KEYS = /Mac|iPhone|iPad/.test(globalThis.navigator?.platform ?? '') ? '⌘C' : 'Ctrl+C';

/**
 * Copies `text` (`what` names it in messages: "The link"); resolves true if the clipboard has it, false if it was
 * shown in `fallback` instead.
 */
export async function copyText(
  text: string,
  what: string,
  { status, fallback }: CopyTargets,
  copiedMessage = `${what} copied.`,
): Promise<boolean> {
  fallback.hidden = true;
  let reason: string;
  if (typeof navigator.clipboard?.writeText === 'function') {
    try {
      await navigator.clipboard.writeText(text);
      status.textContent = copiedMessage;
      return true;
    } catch (error) {
      reason = `the browser refused (${error instanceof Error ? error.message : String(error)})`;
    }
  } else {
    reason = 'this page has no clipboard access (pages served over plain http do not)';
  }
  fallback.value = text;
  fallback.hidden = false;
  fallback.focus();
  fallback.select();
  status.textContent = `Could not copy: ${reason}. ${what} is selected in the field: press ${COPY_KEYS} to copy it.`;
  return false;
}
