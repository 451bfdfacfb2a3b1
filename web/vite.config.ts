/**
 * Vite configuration of the Creature Farm web app. The Vite root is `web/`
 * (index.html, src/, public/), the production build goes to `web/dist/`.
 * `base: './'` keeps every URL relative, so the built site can be hosted
 * from any folder of any static server.
 */
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const webRoot = fileURLToPath(new URL('.', import.meta.url));

export default defineConfig({
  root: webRoot,
  base: './',
  publicDir: 'public',
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    // three.js alone is ~600 kB minified; the warning at 500 kB would fire
    // on every build once the playground lands without telling us anything.
    chunkSizeWarningLimit: 1500,
    // bench.html is the browser benchmark's page (scripts/bench-browser.mjs):
    // built beside the app, linked from nowhere.
    rolldownOptions: {
      input: {
        main: fileURLToPath(new URL('index.html', import.meta.url)),
        bench: fileURLToPath(new URL('bench.html', import.meta.url)),
      },
    },
  },
  // Workers are module workers (`new Worker(url, { type: 'module' })`), so
  // they are bundled as ES modules too.
  worker: { format: 'es' },
  server: { port: 5173, host: 'localhost' },
  preview: { port: 4173, host: 'localhost' },
});
