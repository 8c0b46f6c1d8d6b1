/**
 * axe-core (through @axe-core/playwright) on what the page shows now, open shadow roots and frames included. Every
 * violation counts, whatever its impact (minor and moderate too), with the nodes it was found on.
 */

import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';

/** Each violation as one line: rule, impact, what it asks, and where (up to 5 nodes). */
export async function axeViolations(page: Page, include?: string): Promise<string[]> {
  const builder = new AxeBuilder({ page });
  if (include) builder.include(include);
  const { violations } = await builder.analyze();
  return violations.map(
    (v) =>
      `${v.id} (${v.impact ?? 'no impact'}): ${v.help}. At ${v.nodes
        .slice(0, 5)
        .map((n) => JSON.stringify(n.target))
        .join('; ')}${v.nodes.length > 5 ? ` and ${v.nodes.length - 5} more` : ''}`,
  );
}
