import { defineConfig } from 'vitest/config';

export default defineConfig({
  // Relative base: dist/ works from any sub-path of a course site.
  base: './',
  build: { target: 'es2022' },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    benchmark: { include: ['tests/bench/**/*.bench.ts'] },
  },
});
