/**
 * The page's handle on the evaluator checker (`lint.worker.ts`): one
 * promise per check, answered by id. A checker that traps is replaced on
 * the next check, so one bad text cannot switch checking off.
 */
import { isLintToMain, type MainToLint } from '../protocol/lint';
import type { EvaluatorDiagnostic } from '../protocol/views';
import { ReplaceableWorker } from './replaceable-worker';

/** A check's answer: its diagnostics, or the names. */
type LintAnswer = { diagnostics: EvaluatorDiagnostic[] } | { names: string[] };

/** Why the checks in flight fail when the checker stopped by itself. */
const CHECKER_STOPPED = 'the evaluator checker stopped; it restarts on the next check';

export class LintClient {
  private readonly host: ReplaceableWorker<LintAnswer>;
  private functionsResolve: ((f: Array<{ name: string; help: string }>) => void) | null = null;
  /** The language's built-in functions (name, help), once the checker has started. */
  readonly functions: Promise<Array<{ name: string; help: string }>>;

  constructor(module: WebAssembly.Module) {
    this.functions = new Promise((resolve) => (this.functionsResolve = resolve));
    this.host = new ReplaceableWorker({
      spawn: () =>
        new Worker(new URL('./lint.worker.ts', import.meta.url), { type: 'module', name: 'evaluator-checker' }),
      init: (worker) => worker.postMessage({ type: 'lint/init', module } satisfies MainToLint),
      onMessage: (data) => this.receive(data),
      crashed: () => CHECKER_STOPPED,
    });
    this.host.start();
  }

  /** Diagnostics of `source` against the task (empty when it is valid). */
  check(source: string, taskJson: string, creatureJson: string): Promise<EvaluatorDiagnostic[]> {
    return this.request({ type: 'lint/check', id: 0, source, taskJson, creatureJson }, (a) =>
      'diagnostics' in a ? a.diagnostics : undefined,
    );
  }

  /** The names an evaluator of this task can read, for autocomplete. */
  names(taskJson: string, creatureJson: string): Promise<string[]> {
    return this.request({ type: 'lint/names', id: 0, taskJson, creatureJson }, (a) =>
      'names' in a ? a.names : undefined,
    );
  }

  private request<T>(msg: MainToLint, pick: (a: LintAnswer) => T | undefined): Promise<T> {
    return this.host.request((id) => ({ ...msg, id }), pick, [], { what: msg.type });
  }

  terminate(): void {
    this.host.stop('the evaluator checker was stopped');
  }

  private receive(msg: unknown): void {
    if (!isLintToMain(msg)) return;
    const { pending } = this.host;
    if (msg.type === 'lint/ready') {
      this.functionsResolve?.(msg.functions);
      this.functionsResolve = null;
    } else if (msg.type === 'lint/result') pending.resolve(msg.id, { diagnostics: msg.diagnostics });
    else if (msg.type === 'lint/names-result') pending.resolve(msg.id, { names: msg.names });
    else {
      if (msg.id !== null) pending.reject(msg.id, new Error(`${msg.during}: ${msg.message}`));
      if (msg.fatal) this.host.stop(CHECKER_STOPPED);
    }
  }
}
