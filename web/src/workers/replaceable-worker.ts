/**
 * A request/response worker that a hostile input cannot switch off: it is
 * started on the first request (or at once), and after it crashed, trapped
 * or was stopped the next request starts a new one. It owns the worker and
 * its requests in flight (`PendingRequests`), which fail when it goes. The
 * lint, play and import clients are one each; what their messages mean
 * stays theirs (`onMessage`).
 */
import { PendingRequests, type RequestOptions } from '../protocol/rpc';

export interface ReplaceableWorkerOptions {
  /** Starts the module worker (the client's `new Worker(new URL(…))`, so the bundler finds it). */
  spawn(): Worker;
  /** Sends a new worker its first message (the compiled module). */
  init(worker: Worker): void;
  /** Every message the worker sends, unchecked (the client checks its shape). */
  onMessage(data: unknown): void;
  /** Why the requests in flight fail when the worker itself failed (`event`: its error). */
  crashed(event: ErrorEvent): string;
}

export class ReplaceableWorker<Answer> {
  private worker: Worker | null = null;
  /** The requests in flight: the client answers them from its messages. */
  readonly pending = new PendingRequests<Answer>();

  constructor(private readonly options: ReplaceableWorkerOptions) {}

  /** Sends `message(id)` to the worker (started if there is none) and waits for the answer picked by `pick`. */
  request<T>(
    message: (id: number) => unknown,
    pick: (answer: Answer) => T | undefined,
    transfer: Transferable[] = [],
    options: RequestOptions = {},
  ): Promise<T> {
    const worker = this.worker ?? this.start();
    return this.pending.request((id) => worker.postMessage(message(id), transfer), pick, options);
  }

  /** Starts the worker now if there is none. */
  start(): Worker {
    if (this.worker) return this.worker;
    const worker = this.options.spawn();
    this.worker = worker;
    worker.onmessage = (event: MessageEvent<unknown>) => this.options.onMessage(event.data);
    worker.onerror = (event: ErrorEvent) => {
      event.preventDefault();
      this.stop(this.options.crashed(event));
    };
    this.options.init(worker);
    return worker;
  }

  /** Stops the worker, failing every request in flight with `why`; the next request starts a new one. */
  stop(why: string): void {
    this.worker?.terminate();
    this.worker = null;
    this.pending.rejectAll(new Error(why));
  }
}
