import { defineConfig } from 'vitest/config';

export default defineConfig({
  // Relative base: dist/ works from any sub-path of a course site.
  base: './',
  // three.js alone is about 500 kB minified; one chunk is intended.
  build: { target: 'es2022', chunkSizeWarningLimit: 1000 },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    benchmark: { include: ['tests/bench/**/*.bench.ts'] },
  },
});
