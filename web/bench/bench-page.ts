/**
 * The benchmark page (web/bench/index.html, built into the test build only and linked from nowhere): it exposes
 * `window.__bench.baseline(...)`, which runs one generation of a creature
 * task on the Rapier-in-JavaScript baseline (`rapier-baseline.worker.ts`) and
 * returns its timing. `scripts/bench-browser.mjs` calls it and compares with
 * the playground's own in-WASM loop, measured through the farm page.
 */
import type { BaselineRequest, BaselineResult } from './baseline-types';

declare global {
  interface Window {
    __bench?: { baseline: (req: BaselineRequest) => Promise<BaselineResult> };
  }
}

function baseline(req: BaselineRequest): Promise<BaselineResult> {
  const worker = new Worker(new URL('./rapier-baseline.worker.ts', import.meta.url), {
    type: 'module',
    name: 'rapier-baseline',
  });
  return new Promise((resolve) => {
    worker.onmessage = (e: MessageEvent<BaselineResult>) => {
      worker.terminate();
      resolve(e.data);
    };
    worker.onerror = (e: ErrorEvent) => {
      worker.terminate();
      resolve({ ok: false, message: e.message || 'the baseline worker failed' });
    };
    worker.postMessage(req);
  });
}

window.__bench = { baseline };
const status = document.getElementById('bench-status');
if (status) status.dataset.ready = '1';
