import { describe, expect, it } from 'vitest';
import { describeWasmError, isWasmTrap, MAX_ERROR_MESSAGE_CHARS, PanicCapture } from '../web/src/workers/wasm-errors';

/** A minimal module exporting `f`, whose body is `unreachable`: what a Rust panic ends in. */
const TRAP_MODULE = new Uint8Array([
  0x00,
  0x61,
  0x73,
  0x6d,
  0x01,
  0x00,
  0x00,
  0x00, // magic, version
  0x01,
  0x04,
  0x01,
  0x60,
  0x00,
  0x00, // type section: () -> ()
  0x03,
  0x02,
  0x01,
  0x00, // function section: one func of type 0
  0x07,
  0x05,
  0x01,
  0x01,
  0x66,
  0x00,
  0x00, // export "f" = func 0
  0x0a,
  0x05,
  0x01,
  0x03,
  0x00,
  0x00,
  0x0b, // code: no locals, unreachable, end
]);

function realTrap(): unknown {
  const instance = new WebAssembly.Instance(new WebAssembly.Module(TRAP_MODULE));
  try {
    (instance.exports.f as () => void)();
  } catch (err) {
    return err;
  }
  throw new Error('the trap module did not trap');
}

describe('panic capture', () => {
  it('forwards console.error and remembers its text once', () => {
    const seen: unknown[][] = [];
    const fakeConsole = { error: (...args: unknown[]) => void seen.push(args) };
    let now = 1000;
    const capture = new PanicCapture(fakeConsole, () => now);
    fakeConsole.error('panicked at src/web.rs:10:5:', 'index out of bounds');
    expect(seen).toEqual([['panicked at src/web.rs:10:5:', 'index out of bounds']]);
    now = 1500;
    expect(capture.take()).toBe('panicked at src/web.rs:10:5: index out of bounds');
    expect(capture.take()).toBeNull();
  });

  it('ignores a message older than the limit', () => {
    const c = { error: (..._args: unknown[]) => undefined };
    let now = 0;
    const capture = new PanicCapture(c, () => now);
    c.error('old');
    now = 10_000;
    expect(capture.take(5_000)).toBeNull();
  });
});

describe('describing WASM errors', () => {
  it('marks a real trap fatal and attaches the panic text', () => {
    const trap = realTrap();
    expect(isWasmTrap(trap)).toBe(true);
    const d = describeWasmError(trap, 'panicked at src/web.rs:3:1: bad index\n');
    expect(d.fatal).toBe(true);
    expect(d.message).toMatch(/^Rust panic: panicked at src\/web\.rs:3:1: bad index \(.*unreachable.*\)$/);
    expect(describeWasmError(trap, null).message).toMatch(/no panic message was captured/);
  });

  it('passes a Rust Err (a JS Error) through as not fatal', () => {
    const d = describeWasmError(new Error('config: population_size must be at least 2 (line 1, column 22)'), 'stale');
    expect(d).toEqual({ message: 'config: population_size must be at least 2 (line 1, column 22)', fatal: false });
    expect(describeWasmError(new TypeError('x is not a function'), null).message).toBe(
      'TypeError: x is not a function',
    );
  });

  it('describes thrown non-errors and clips long messages', () => {
    expect(describeWasmError('plain string', null).message).toBe('plain string');
    expect(describeWasmError({ code: 3 }, null).message).toBe('{"code":3}');
    const long = describeWasmError(new Error('x'.repeat(10_000)), null).message;
    expect(long.length).toBe(MAX_ERROR_MESSAGE_CHARS + 1);
  });
});
