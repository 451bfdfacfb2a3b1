/**
 * The evaluator checker: a small worker with its own WASM instance that
 * compiles evaluator text against the task's names as the user types
 * (`checkEvaluator`), so checking never waits behind a generation being
 * evaluated and never blocks the page. Answers carry the request id; the
 * page drops answers to texts it no longer shows. Messages are `MainToLint`
 * / `LintToMain` in `protocol/lint.ts`.
 */
import { parseDiagnosticsJson } from './diagnostics-json';
import { isMainToLint, type LintToMain } from '../protocol/lint';
import { builtinFunctionsJson, checkEvaluator, instantiate, slotNamesJson } from './sim-binding';
import { describeFailure } from './worker-kit';

declare const self: DedicatedWorkerGlobalScope;

let ready = false;
let poisoned = false;

function post(msg: LintToMain): void {
  self.postMessage(msg);
}

/** The built-in functions for autocomplete, as `[name, help]` pairs or objects. */
function builtinFunctions(): Array<{ name: string; help: string }> {
  const value: unknown = JSON.parse(builtinFunctionsJson());
  if (!Array.isArray(value)) return [];
  const out: Array<{ name: string; help: string }> = [];
  for (const item of value.slice(0, 500)) {
    if (Array.isArray(item) && typeof item[0] === 'string' && typeof item[1] === 'string')
      out.push({ name: item[0], help: item[1] });
    else if (typeof item === 'object' && item !== null && typeof (item as { name?: unknown }).name === 'string') {
      const o = item as { name: string; help?: unknown; signature?: unknown };
      out.push({
        name: o.name,
        help: typeof o.help === 'string' ? o.help : typeof o.signature === 'string' ? o.signature : '',
      });
    }
  }
  return out;
}

/** Slot names of a task (empty when the module cannot list them). */
function slotNames(taskJson: string, creatureJson: string): string[] {
  const value: unknown = JSON.parse(slotNamesJson(taskJson, creatureJson));
  return Array.isArray(value) ? value.filter((n): n is string => typeof n === 'string').slice(0, 100_000) : [];
}

self.onmessage = async (event: MessageEvent<unknown>) => {
  const msg = event.data;
  if (poisoned) return;
  if (!isMainToLint(msg)) {
    post({ type: 'lint/error', id: null, during: 'reading a message', message: 'unknown message', fatal: false });
    return;
  }
  if (msg.type === 'lint/init') {
    if (ready) return;
    try {
      await instantiate(msg.module);
      const functions = builtinFunctions();
      ready = true;
      post({ type: 'lint/ready', functions });
    } catch (err) {
      poisoned = true;
      post({
        type: 'lint/error',
        id: null,
        during: 'starting the evaluator checker',
        message: describeFailure(err).message,
        fatal: true,
      });
    }
    return;
  }
  if (!ready) {
    post({
      type: 'lint/error',
      id: msg.id,
      during: 'checking the evaluator',
      message: 'the checker is not ready yet',
      fatal: false,
    });
    return;
  }
  try {
    if (msg.type === 'lint/names') {
      post({ type: 'lint/names-result', id: msg.id, names: slotNames(msg.taskJson, msg.creatureJson) });
      return;
    }
    const diagnostics = parseDiagnosticsJson(checkEvaluator(msg.source, msg.taskJson, msg.creatureJson));
    post({ type: 'lint/result', id: msg.id, diagnostics });
  } catch (err) {
    const d = describeFailure(err);
    if (d.fatal) poisoned = true;
    post({ type: 'lint/error', id: msg.id, during: 'checking the evaluator', message: d.message, fatal: d.fatal });
  }
};
