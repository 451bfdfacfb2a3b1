import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import * as toolchain from '../scripts/lib/toolchain.mjs';

const { wasmBindgenPinFromManifest, parseWasmBindgenVersion } = toolchain as {
  wasmBindgenPinFromManifest: (text: string, file: string) => string | null;
  parseWasmBindgenVersion: (output: string | null) => string | null;
};

describe('wasm-bindgen version pin', () => {
  it('reads the pin of the real workspace manifest', () => {
    const text = readFileSync(new URL('../rust/Cargo.toml', import.meta.url), 'utf8');
    const version = wasmBindgenPinFromManifest(text, 'rust/Cargo.toml');
    expect(version).toMatch(/^\d+\.\d+\.\d+$/);
    expect(text).toContain(`wasm-bindgen = "=${version}"`);
  });

  it('reads plain and table forms in either dependency table', () => {
    expect(wasmBindgenPinFromManifest('[workspace.dependencies]\nwasm-bindgen = "=0.2.99"\n', 'a')).toBe('0.2.99');
    expect(
      wasmBindgenPinFromManifest('[dependencies]\nwasm-bindgen = { version = "=1.2.3", optional = true } # why\n', 'b'),
    ).toBe('1.2.3');
  });

  it('ignores other tables and workspace references', () => {
    expect(wasmBindgenPinFromManifest('[dev-dependencies]\nwasm-bindgen = "=0.2.1"\n', 'c')).toBeNull();
    expect(
      wasmBindgenPinFromManifest('[dependencies]\nwasm-bindgen = { workspace = true, optional = true }\n', 'd'),
    ).toBeNull();
    expect(wasmBindgenPinFromManifest('[dependencies]\nwasm-bindgen-futures = "=0.4.1"\n', 'e')).toBeNull();
  });

  it('refuses a pin that is not exact, naming file and line', () => {
    expect(() => wasmBindgenPinFromManifest('[dependencies]\n\nwasm-bindgen = "0.2"\n', 'rust/x/Cargo.toml')).toThrow(
      /^rust\/x\/Cargo\.toml:3: wasm-bindgen is "0\.2"; it must be pinned exactly/,
    );
  });

  it('reads the CLI version output', () => {
    expect(parseWasmBindgenVersion('wasm-bindgen 0.2.130')).toBe('0.2.130');
    expect(parseWasmBindgenVersion('wasm-bindgen 0.2.130 (abc1234 2025-01-01)')).toBe('0.2.130');
    expect(parseWasmBindgenVersion(null)).toBeNull();
    expect(parseWasmBindgenVersion('cargo 1.95.0')).toBeNull();
  });
});
