/**
 * Turns what a WASM call throws into a message the page can show.
 *
 * Two kinds of failure come out of wasm-bindgen code:
 * - an `Err` returned by Rust arrives as a thrown JS `Error` with the Rust
 *   message (e.g. a bad NEAT config); the instance is fine afterwards;
 * - a Rust panic ends in a WebAssembly trap (`RuntimeError: unreachable`),
 *   whose own message says nothing. A panic hook on the Rust side (in the
 *   style of `console_error_panic_hook`) writes the panic message with
 *   `console.error` just before the trap, so we keep the last thing written
 *   there and attach it. After a trap the instance may be inconsistent: the
 *   error is `fatal` and the worker is replaced.
 *
 * No DOM or worker globals: the console is passed in, so this is unit-tested.
 */

/** The part of `console` we wrap. */
export interface ErrorConsole {
  error: (...args: unknown[]) => void;
}

/** Remembers the most recent `console.error` text (a panic message, if one came). */
export class PanicCapture {
  private last: { text: string; at: number } | null = null;

  /** Wraps `target.error` so every call is remembered, then forwarded unchanged. */
  constructor(
    target: ErrorConsole,
    private readonly now: () => number = () => Date.now(),
  ) {
    const original = target.error.bind(target);
    target.error = (...args: unknown[]) => {
      this.last = { text: args.map((a) => (typeof a === 'string' ? a : String(a))).join(' '), at: this.now() };
      original(...args);
    };
  }

  /**
   * The text written within the last `maxAgeMs` (a panic hook writes just
   * before the trap), then forgets it so an old message is never reused.
   */
  take(maxAgeMs = 5_000): string | null {
    const last = this.last;
    this.last = null;
    if (!last || this.now() - last.at > maxAgeMs) return null;
    return last.text;
  }
}

/** What the page is told about a failure. */
export interface DescribedError {
  message: string;
  /** True for a WASM trap: the module instance must not be used again. */
  fatal: boolean;
}

/** Longest message passed on; a panic's backtrace can be long. */
export const MAX_ERROR_MESSAGE_CHARS = 2_000;

function clip(text: string): string {
  return text.length > MAX_ERROR_MESSAGE_CHARS ? `${text.slice(0, MAX_ERROR_MESSAGE_CHARS)}…` : text;
}

/** Is `err` a WebAssembly trap (what a Rust panic ends in)? */
export function isWasmTrap(err: unknown): boolean {
  return typeof WebAssembly !== 'undefined' && err instanceof WebAssembly.RuntimeError;
}

/**
 * Describes a thrown value. `panicText` is what a panic hook wrote, if
 * anything; it is used only for traps.
 */
export function describeWasmError(err: unknown, panicText: string | null): DescribedError {
  if (isWasmTrap(err)) {
    const trap = err instanceof Error ? err.message : String(err);
    const message = panicText
      ? `Rust panic: ${panicText.trim()} (${trap})`
      : `WASM trap: ${trap} (no panic message was captured)`;
    return { message: clip(message), fatal: true };
  }
  if (err instanceof Error) {
    const name = err.name && err.name !== 'Error' ? `${err.name}: ` : '';
    return { message: clip(`${name}${err.message}`), fatal: false };
  }
  return { message: clip(typeof err === 'string' ? err : (JSON.stringify(err) ?? String(err))), fatal: false };
}
