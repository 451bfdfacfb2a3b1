/**
 * The page's handle on the evaluator checker (`lint.worker.ts`): one
 * promise per check, answered by id. A checker that traps is replaced on
 * the next check, so one bad text cannot switch checking off.
 */
import { isLintToMain, type MainToLint } from '../protocol/lint';
import { PendingRequests } from '../protocol/rpc';
import type { EvaluatorDiagnostic } from '../protocol/views';

/** A check's answer: its diagnostics, or the names. */
type LintAnswer = { diagnostics: EvaluatorDiagnostic[] } | { names: string[] };

export class LintClient {
  private worker: Worker | null = null;
  private readonly pending = new PendingRequests<LintAnswer>();
  private functionsResolve: ((f: Array<{ name: string; help: string }>) => void) | null = null;
  /** The language's built-in functions (name, help), once the checker has started. */
  readonly functions: Promise<Array<{ name: string; help: string }>>;

  constructor(private readonly module: WebAssembly.Module) {
    this.functions = new Promise((resolve) => (this.functionsResolve = resolve));
    this.start();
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
    const worker = this.worker ?? this.start();
    return this.pending.request((id) => worker.postMessage({ ...msg, id }), pick, { what: msg.type });
  }

  terminate(): void {
    this.worker?.terminate();
    this.worker = null;
    this.pending.rejectAll(new Error('the evaluator checker was stopped'));
  }

  private start(): Worker {
    const worker = new Worker(new URL('./lint.worker.ts', import.meta.url), {
      type: 'module',
      name: 'evaluator-checker',
    });
    this.worker = worker;
    worker.onmessage = (event: MessageEvent<unknown>) => {
      const msg = event.data;
      if (!isLintToMain(msg)) return;
      if (msg.type === 'lint/ready') {
        this.functionsResolve?.(msg.functions);
        this.functionsResolve = null;
        return;
      }
      if (msg.type === 'lint/result') this.pending.resolve(msg.id, { diagnostics: msg.diagnostics });
      else if (msg.type === 'lint/names-result') this.pending.resolve(msg.id, { names: msg.names });
      else {
        if (msg.id !== null) this.pending.reject(msg.id, new Error(`${msg.during}: ${msg.message}`));
        if (msg.fatal) this.replace();
      }
    };
    worker.onerror = (event: ErrorEvent) => {
      event.preventDefault();
      this.replace();
    };
    worker.postMessage({ type: 'lint/init', module: this.module });
    return worker;
  }

  private replace(): void {
    this.worker?.terminate();
    this.worker = null;
    this.pending.rejectAll(new Error('the evaluator checker stopped; it restarts on the next check'));
  }
}
