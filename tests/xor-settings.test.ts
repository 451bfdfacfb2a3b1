import { describe, expect, it } from 'vitest';
import { MAX_CONFIG_CHARS, parseXorSettings } from '../web/src/xor/xor-settings';

const base = { seed: '1', maxGenerations: '300', configJson: '{}' };

describe('XOR settings form', () => {
  it('parses good input', () => {
    expect(parseXorSettings(base)).toEqual({ ok: true, settings: { seed: 1, maxGenerations: 300, configJson: '{}' } });
    expect(parseXorSettings({ ...base, seed: ' 4294967295 ', configJson: '  ' })).toEqual({
      ok: true,
      settings: { seed: 4294967295, maxGenerations: 300, configJson: '{}' },
    });
  });

  it('names the bad field', () => {
    const r1 = parseXorSettings({ ...base, seed: '-3' });
    expect(r1.ok || r1.error).toMatch(/^Seed:/);
    const r2 = parseXorSettings({ ...base, seed: '4294967296' });
    expect(r2.ok || r2.error).toMatch(/^Seed: 4294967296 is outside/);
    const r3 = parseXorSettings({ ...base, maxGenerations: '0' });
    expect(r3.ok || r3.error).toMatch(/^Generation limit:/);
    const r4 = parseXorSettings({ ...base, maxGenerations: '1e3' });
    expect(r4.ok || r4.error).toMatch(/^Generation limit: expected a whole number/);
  });

  it('wants the config to be a JSON object of bounded size', () => {
    const r1 = parseXorSettings({ ...base, configJson: '{"population_size": ' });
    expect(r1.ok || r1.error).toMatch(/^NEAT config: not valid JSON/);
    const r2 = parseXorSettings({ ...base, configJson: '[1, 2]' });
    expect(r2.ok || r2.error).toMatch(/expected a JSON object/);
    const r3 = parseXorSettings({ ...base, configJson: `{"a": "${'x'.repeat(MAX_CONFIG_CHARS)}"}` });
    expect(r3.ok || r3.error).toMatch(/more than/);
  });
});
