// `node tests/bench/plots/run.mjs`: loads ./run.ts through Vite's module runner (TypeScript, no extra dependency).
import { fileURLToPath } from 'node:url';
import { runnerImport } from 'vite';

const { module } = await runnerImport(fileURLToPath(new URL('./run.ts', import.meta.url)), { configFile: false, logLevel: 'warn' });
await module.main();
