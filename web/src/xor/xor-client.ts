/**
 * The main thread's handle on the XOR worker: starts the module worker,
 * checks every message that comes back against `protocol/xor.ts`, queues
 * commands until the worker is ready, and replaces the worker after a fatal
 * error (a WASM trap) or a crash, so the page keeps working.
 */
import { isWorkerToMain, type MainToWorker, type WorkerToMain } from '../protocol/xor';

/** What the page hears from the client. */
export interface XorClientEvents {
  /** A checked message from the worker. */
  message: (msg: WorkerToMain) => void;
}

export class XorWorkerClient {
  private worker: Worker | null = null;
  private ready = false;
  private queue: MainToWorker[] = [];

  constructor(private readonly onMessage: XorClientEvents['message']) {}

  /** Sends a command, starting a worker first if there is none. */
  send(msg: MainToWorker): void {
    const worker = this.ensureWorker();
    if (this.ready) worker.postMessage(msg);
    else this.queue.push(msg);
  }

  /** Stops and drops the worker (the next `send` starts a fresh one). */
  terminate(): void {
    this.worker?.terminate();
    this.worker = null;
    this.ready = false;
    this.queue = [];
  }

  /** Starts the worker now (so the WASM module loads before the first click). */
  warmUp(): void {
    this.ensureWorker();
  }

  private ensureWorker(): Worker {
    if (this.worker) return this.worker;
    const worker = new Worker(new URL('./xor.worker.ts', import.meta.url), { type: 'module', name: 'xor-evolution' });
    worker.onmessage = (event: MessageEvent<unknown>) => this.receive(worker, event.data);
    worker.onerror = (event: ErrorEvent) => {
      // An uncaught error or a failed module load: the worker is unusable.
      event.preventDefault();
      const where = event.filename ? ` (${event.filename}:${event.lineno}:${event.colno})` : '';
      this.fail(worker, `${event.message || 'the worker failed to start'}${where}`, 'running the worker');
    };
    worker.onmessageerror = () =>
      this.fail(worker, 'a message from the worker could not be read', 'receiving a message');
    this.worker = worker;
    this.ready = false;
    return worker;
  }

  private receive(worker: Worker, data: unknown): void {
    if (worker !== this.worker) return; // a message from a replaced worker
    if (!isWorkerToMain(data)) {
      this.onMessage({
        type: 'error',
        during: 'receiving a message',
        message: 'the worker sent a message of unknown shape',
        fatal: false,
      });
      return;
    }
    if (data.type === 'ready') {
      this.ready = true;
      const queued = this.queue;
      this.queue = [];
      for (const msg of queued) worker.postMessage(msg);
    }
    if (data.type === 'error' && data.fatal) this.terminate();
    this.onMessage(data);
  }

  private fail(worker: Worker, message: string, during: string): void {
    if (worker !== this.worker) return;
    this.terminate();
    this.onMessage({ type: 'error', during, message, fatal: true });
  }
}
