/**
 * Layout checks that see what a user sees: boxes that stick out of their container, fields too narrow for their
 * value, boxes that overlap, and whether a focused control is really visible (WCAG 2.4.11). Each walks open shadow
 * roots too, so they work for <arcball-viewer> as well as for the page.
 */

import type { Locator, Page } from '@playwright/test';

/**
 * Elements inside `container` (and inside open shadow roots in it) whose box sticks out of the container's box
 * sideways by more than half a pixel, unless an ancestor in between clips or scrolls them (overflow-x not visible).
 */
export async function overflowingSideways(container: Locator): Promise<string[]> {
  return container.evaluate((root) => {
    const box = root.getBoundingClientRect();
    const out: string[] = [];
    const parentOf = (el: Element): Element | null =>
      el.parentElement ?? ((el.parentNode as ShadowRoot | null)?.host as Element | undefined) ?? null;
    const clipped = (el: Element) => {
      for (let p = parentOf(el); p && p !== root; p = parentOf(p)) if (getComputedStyle(p).overflowX !== 'visible') return true;
      return false;
    };
    const visit = (parent: Element | ShadowRoot) => {
      for (const el of parent.children) {
        const r = el.getBoundingClientRect();
        if ((r.width > 0 || r.height > 0) && (r.right > box.right + 0.5 || r.left < box.left - 0.5) && !clipped(el)) {
          const name = el.getAttribute('name') ?? el.getAttribute('aria-label') ?? el.className;
          out.push(`<${el.tagName.toLowerCase()} ${name}> spans ${r.left.toFixed(1)}…${r.right.toFixed(1)}, outside ${box.left.toFixed(1)}…${box.right.toFixed(1)}`);
        }
        if (el.shadowRoot) visit(el.shadowRoot);
        visit(el);
      }
    };
    if (root.shadowRoot) visit(root.shadowRoot);
    visit(root);
    return out;
  });
}

/** Text fields inside `container` (and its open shadow roots) that cannot show their whole value. */
export async function cutOffFields(container: Locator): Promise<string[]> {
  return container.evaluate((root) => {
    const out: string[] = [];
    const visit = (parent: Element | ShadowRoot) => {
      for (const el of parent.querySelectorAll('*')) {
        if (el instanceof HTMLInputElement && el.type === 'text' && el.offsetParent !== null && el.scrollWidth > el.clientWidth) {
          out.push(`${el.name || el.getAttribute('aria-label')}="${el.value}": ${el.scrollWidth} px of text in ${el.clientWidth} px`);
        }
        if (el.shadowRoot) visit(el.shadowRoot);
      }
    };
    if (root.shadowRoot) visit(root.shadowRoot);
    visit(root);
    return out;
  });
}

/** How far the page scrolls sideways: its scrollWidth beyond its clientWidth (0 when it does not). */
export async function sidewaysScroll(page: Page): Promise<number> {
  return page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
}

/**
 * Pairs of the elements matching `selector` (in the document) that overlap, as seen, by more than a pixel each way,
 * leaving out an element and its own ancestors or descendants. Each box is cut to its scrolling or clipping ancestors
 * (the cube's pane scrolls what is under the cube inside itself on a desktop, so boxes scrolled out of it are not
 * over what lies below the pane).
 */
export async function overlappingPairs(page: Page, selector: string): Promise<string[]> {
  return page.evaluate((selector) => {
    const describe = (el: Element) =>
      `<${el.tagName.toLowerCase()} ${el.getAttribute('name') ?? el.id ?? ''}${el.className ? `.${el.className}` : ''}> "${(el.textContent ?? '').trim().slice(0, 30)}"`;
    const visibleBox = (el: Element) => {
      const r = el.getBoundingClientRect();
      let { left, top, right, bottom } = r;
      for (let p = el.parentElement; p; p = p.parentElement) {
        const style = getComputedStyle(p);
        if (style.overflowX === 'visible' && style.overflowY === 'visible') continue;
        const c = p.getBoundingClientRect();
        left = Math.max(left, c.left);
        top = Math.max(top, c.top);
        right = Math.min(right, c.right);
        bottom = Math.min(bottom, c.bottom);
      }
      return { left, top, right, bottom };
    };
    const shown = [...document.querySelectorAll(selector)]
      .map((el) => ({ el, r: visibleBox(el) }))
      .filter(({ el, r }) => r.right - r.left > 0 && r.bottom - r.top > 0 && getComputedStyle(el).visibility !== 'hidden');
    const out: string[] = [];
    for (let i = 0; i < shown.length; i++) {
      for (let j = i + 1; j < shown.length; j++) {
        const a = shown[i]!;
        const b = shown[j]!;
        if (a.el.contains(b.el) || b.el.contains(a.el)) continue;
        const dx = Math.min(a.r.right, b.r.right) - Math.max(a.r.left, b.r.left);
        const dy = Math.min(a.r.bottom, b.r.bottom) - Math.max(a.r.top, b.r.top);
        if (dx > 1 && dy > 1) out.push(`${describe(a.el)} overlaps ${describe(b.el)} by ${dx.toFixed(0)}×${dy.toFixed(0)} px`);
      }
    }
    return out;
  }, selector);
}

export interface FocusStop {
  /** What has the focus: tag, name or label. */
  readonly what: string;
  /** Whether its box lies in the viewport (the part of it that fits, for a box taller or wider than the viewport). */
  readonly inViewport: boolean;
  /** Whether the element at its centre is it or inside it (nothing covers it). */
  readonly uncovered: boolean;
}

/**
 * Tabs through a freshly loaded page (nothing focused yet, so the first Tab goes to its first control), as a keyboard
 * user does, and reports each control that takes the focus, until the focus comes round again (at most `limit`
 * presses).
 */
export async function tabThrough(page: Page, limit = 120): Promise<FocusStop[]> {
  await page.evaluate(() => delete (window as { __tabStops?: unknown }).__tabStops);
  const stops: FocusStop[] = [];
  const seen = new Set<number>();
  for (let i = 0; i < limit; i++) {
    await page.keyboard.press('Tab');
    const stop = await page.evaluate(() => {
      let el = document.activeElement;
      while (el?.shadowRoot?.activeElement) el = el.shadowRoot.activeElement;
      if (!el || el === document.body) return null;
      const known = ((window as { __tabStops?: Map<Element, number> }).__tabStops ??= new Map());
      if (!known.has(el)) known.set(el, known.size);
      const r = el.getBoundingClientRect();
      const vw = document.documentElement.clientWidth;
      const vh = document.documentElement.clientHeight;
      const fitsX = r.width <= vw ? r.left >= -0.5 && r.right <= vw + 0.5 : r.left <= 0 && r.right >= vw;
      const fitsY = r.height <= vh ? r.top >= -0.5 && r.bottom <= vh + 0.5 : r.top <= 0 && r.bottom >= vh;
      const cx = Math.min(Math.max(r.left + r.width / 2, 0), vw - 1);
      const cy = Math.min(Math.max(r.top + r.height / 2, 0), vh - 1);
      const root = el.getRootNode() as Document | ShadowRoot;
      const hit = root.elementFromPoint(cx, cy);
      const label = el.getAttribute('name') ?? el.getAttribute('aria-label') ?? el.textContent?.trim().slice(0, 30) ?? '';
      const value = el instanceof HTMLInputElement && el.type === 'radio' ? `=${el.value}` : '';
      return {
        key: known.get(el)!,
        what: `<${el.tagName.toLowerCase()} ${label}${value}>`,
        inViewport: fitsX && fitsY,
        uncovered: !!hit && (hit === el || el.contains(hit)),
      };
    });
    if (!stop) continue;
    if (seen.has(stop.key)) break;
    seen.add(stop.key);
    stops.push({ what: stop.what, inViewport: stop.inViewport, uncovered: stop.uncovered });
  }
  return stops;
}

/** The window sizes a page must work at: a phone, 200 % zoom of a small laptop, a tiny window, a desktop. */
export const VIEWPORTS = [
  { name: 'a phone', width: 390, height: 844 },
  { name: '200 % zoom', width: 640, height: 400 },
  { name: 'a tiny window', width: 320, height: 256 },
  { name: 'a desktop', width: 1280, height: 800 },
] as const;
