/**
 * Small pieces every farm worker uses: a prompt "continue after pending
 * messages" (a MessageChannel task, without the 4 ms clamp of nested
 * timers), and turning a failed WASM call into an error message that says
 * whether the instance is still usable (see `wasm-errors.ts`).
 */
import { describeWasmError, PanicCapture, type DescribedError } from './wasm-errors';

/** Runs `fn` once the worker's pending messages have been handled. */
export class Yielder {
  private readonly channel = new MessageChannel();
  private pending: (() => void) | null = null;

  constructor() {
    this.channel.port1.onmessage = () => {
      const fn = this.pending;
      this.pending = null;
      fn?.();
    };
  }

  /** Schedules `fn` (replacing one scheduled before and not yet run). */
  then(fn: () => void): void {
    this.pending = fn;
    this.channel.port2.postMessage(null);
  }

  /** Drops the scheduled function. */
  cancel(): void {
    this.pending = null;
  }
}

/** Captures panic messages (a Rust panic hook writes them to console.error before the trap). */
export const panics = new PanicCapture(console);

/** Describes what a WASM call threw, with the panic message when it trapped. */
export function describeFailure(err: unknown): DescribedError {
  return describeWasmError(err, panics.take());
}
