import { defineConfig, type Plugin } from 'vitest/config';

const ELEMENT_ENTRY = 'src/embed/index.ts';

/** In the dev server, ./arcball-viewer.js (a build output) is served from its source, so the embed example works. */
function serveElementInDev(): Plugin {
  return {
    name: 'arcball-viewer-dev',
    configureServer(server) {
      server.middlewares.use((req, _res, next) => {
        if (req.url?.split('?')[0]?.endsWith('/arcball-viewer.js')) req.url = `/${ELEMENT_ENTRY}`;
        next();
      });
    },
  };
}

/** Where `vite build` writes and `vite preview` serves: dist/, or $ARCBALL_OUT_DIR (parallel e2e runs use their own). */
const OUT_DIR = process.env['ARCBALL_OUT_DIR'] || 'dist';

export default defineConfig(({ mode }) => ({
  // Relative base: dist/ works from any sub-path of a course site.
  base: './',
  plugins: [serveElementInDev()],
  // `vite build --mode element` writes dist/arcball-viewer.js: one self-contained ES module, three.js included.
  build:
    mode === 'element'
      ? {
          outDir: OUT_DIR,
          target: 'es2022',
          emptyOutDir: false,
          copyPublicDir: false,
          minify: true,
          chunkSizeWarningLimit: 1000,
          lib: { entry: ELEMENT_ENTRY, formats: ['es'], fileName: () => 'arcball-viewer.js' },
        }
      : // three.js alone is about 500 kB minified; one chunk is intended.
        { outDir: OUT_DIR, emptyOutDir: true, target: 'es2022', chunkSizeWarningLimit: 1000 },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    benchmark: { include: ['tests/bench/**/*.bench.ts'] },
  },
}));
