#!/usr/bin/env node
// Serves the production build in web/dist on localhost (`npm start`'s last
// step) and prints the address. Uses Vite's preview server, which sets the
// right MIME type for .wasm and serves module workers as built.
//
// Usage: node scripts/serve.mjs [--port N]   (default 4173; the next free port if taken)

import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { preview } from 'vite';
import { ROOT, StepError, runMain, section } from './lib/run.mjs';

function portArg() {
  const i = process.argv.indexOf('--port');
  if (i < 0) return 4173;
  const port = Number(process.argv[i + 1]);
  if (!Number.isInteger(port) || port < 1 || port > 65535) {
    throw new StepError(`--port wants a number from 1 to 65535, got ${process.argv[i + 1]}`);
  }
  return port;
}

await runMain('serve', async () => {
  if (!existsSync(join(ROOT, 'web', 'dist', 'index.html'))) {
    throw new StepError('web/dist/index.html is missing; run `npm run build` first');
  }
  const server = await preview({
    configFile: join(ROOT, 'web', 'vite.config.ts'),
    preview: { port: portArg(), host: 'localhost', open: false },
  });
  section('Creature Farm is running');
  const urls = server.resolvedUrls?.local ?? [];
  for (const url of urls) console.log(`  open ${url}`);
  console.log('  (Ctrl+C stops the server)');
});
