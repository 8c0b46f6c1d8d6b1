/**
 * chart.js is not a dependency of the project: ./run.ts installs it under the temp folder for this benchmark only and
 * aliases the import. What the benchmark uses of it, typed here so that the project's type-check passes without it.
 */
declare module 'chart.js' {
  export class Chart {
    constructor(canvas: HTMLCanvasElement, config: unknown);
    static register(...items: unknown[]): void;
    options: { scales: Record<string, { min?: number; max?: number }> };
    update(mode?: string): void;
    destroy(): void;
  }
  export const LineController: unknown;
  export const LineElement: unknown;
  export const LinearScale: unknown;
  export const PointElement: unknown;
  export const Decimation: unknown;
}
