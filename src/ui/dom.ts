/** Building DOM: element(tag, attributes, ...children). Attributes are set as attributes (never innerHTML). */

export function element<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attributes: Partial<Record<string, string>> = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) if (value !== undefined) el.setAttribute(key, value);
  el.append(...children);
  return el;
}

/**
 * A radio group: a fieldset whose legend names it and one labelled radio per [value, label]; the one whose value is
 * `checked` starts checked.
 */
export function radioGroup(
  name: string,
  legend: string,
  options: readonly (readonly [value: string, label: string])[],
  checked?: string,
): HTMLFieldSetElement {
  return element(
    'fieldset',
    { class: 'setting setting-radio' },
    element('legend', { class: 'setting-legend' }, legend),
    ...options.map(([value, label]) =>
      element('label', {}, element('input', { type: 'radio', name, value, ...(value === checked ? { checked: '' } : {}) }), ` ${label}`),
    ),
  );
}

export interface WindowWatch {
  /** Whether any of `el` is in the window; true until the observer first says otherwise. */
  inWindow(el: Element): boolean;
  disconnect(): void;
}

/**
 * Watches which of `elements` are in the window (IntersectionObserver) and calls `onChange` after each change. During a
 * drag the panel and the code snippet refresh only what is in the window; the rest waits until the drag ends.
 */
export function watchWindow(elements: readonly Element[], onChange: () => void): WindowWatch {
  const outside = new Set<Element>();
  const observer = new IntersectionObserver((entries) => {
    for (const entry of entries) {
      if (entry.isIntersecting) outside.delete(entry.target);
      else outside.add(entry.target);
    }
    onChange();
  });
  for (const el of elements) observer.observe(el);
  return { inWindow: (el) => !outside.has(el), disconnect: () => observer.disconnect() };
}
