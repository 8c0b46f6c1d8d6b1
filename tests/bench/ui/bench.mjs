// `npm run bench:ui`: loads ./run.ts through Vite's module runner (TypeScript, no extra dependency) and runs it.
import { fileURLToPath } from 'node:url';
import { runnerImport } from 'vite';

const { module } = await runnerImport(fileURLToPath(new URL('./run.ts', import.meta.url)), {
  configFile: false,
  logLevel: 'warn',
});
await module.main(process.argv.slice(2));
