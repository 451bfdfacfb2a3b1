/**
 * The page's handle on the evaluator checker (`lint.worker.ts`): one
 * promise per check, answered by id. A checker that traps is replaced on
 * the next check, so one bad text cannot switch checking off.
 */
import { isLintToMain, type MainToLint } from '../protocol/lint';
import type { EvaluatorDiagnostic } from '../protocol/views';

type Waiter = { resolve: (d: EvaluatorDiagnostic[] | string[]) => void; reject: (e: Error) => void };

export class LintClient {
  private worker: Worker | null = null;
  private nextId = 1;
  private readonly waiting = new Map<number, Waiter>();
  private functionsResolve: ((f: Array<{ name: string; help: string }>) => void) | null = null;
  /** The language's built-in functions (name, help), once the checker has started. */
  readonly functions: Promise<Array<{ name: string; help: string }>>;

  constructor(private readonly module: WebAssembly.Module) {
    this.functions = new Promise((resolve) => (this.functionsResolve = resolve));
    this.start();
  }

  /** Diagnostics of `source` against the task (empty when it is valid). */
  check(source: string, taskJson: string, creatureJson: string): Promise<EvaluatorDiagnostic[]> {
    return this.request({ type: 'lint/check', id: 0, source, taskJson, creatureJson }) as Promise<EvaluatorDiagnostic[]>;
  }

  /** The names an evaluator of this task can read, for autocomplete. */
  names(taskJson: string, creatureJson: string): Promise<string[]> {
    return this.request({ type: 'lint/names', id: 0, taskJson, creatureJson }) as Promise<string[]>;
  }

  private request(msg: MainToLint): Promise<EvaluatorDiagnostic[] | string[]> {
    const worker = this.worker ?? this.start();
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.waiting.set(id, { resolve, reject });
      worker.postMessage({ ...msg, id });
    });
  }

  terminate(): void {
    this.worker?.terminate();
    this.worker = null;
    for (const w of this.waiting.values()) w.reject(new Error('the evaluator checker was stopped'));
    this.waiting.clear();
  }

  private start(): Worker {
    const worker = new Worker(new URL('./lint.worker.ts', import.meta.url), { type: 'module', name: 'evaluator-checker' });
    this.worker = worker;
    worker.onmessage = (event: MessageEvent<unknown>) => {
      const msg = event.data;
      if (!isLintToMain(msg)) return;
      if (msg.type === 'lint/ready') {
        this.functionsResolve?.(msg.functions);
        this.functionsResolve = null;
        return;
      }
      const waiter = msg.id === null ? undefined : this.waiting.get(msg.id);
      if (msg.id !== null) this.waiting.delete(msg.id);
      if (msg.type === 'lint/result') waiter?.resolve(msg.diagnostics);
      else if (msg.type === 'lint/names-result') waiter?.resolve(msg.names);
      else {
        waiter?.reject(new Error(`${msg.during}: ${msg.message}`));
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
    for (const w of this.waiting.values()) w.reject(new Error('the evaluator checker stopped; it restarts on the next check'));
    this.waiting.clear();
  }
}
