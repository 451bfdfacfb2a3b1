import { describe, expect, it } from 'vitest';
import { parseGenerationStats } from '../web/src/neat/stats';

describe('generation statistics', () => {
  it('reads the species count', () => {
    expect(parseGenerationStats('{"generation": 3, "species_count": 5, "species": []}').species).toBe(5);
    expect(parseGenerationStats('{"species": [{"id": 1}, {"id": 2}]}').species).toBe(2);
  });

  it('gives null for a missing or malformed count', () => {
    expect(parseGenerationStats('{}').species).toBeNull();
    expect(parseGenerationStats('{"species": -1}').species).toBeNull();
    expect(parseGenerationStats('{"species": "5"}').species).toBeNull();
  });

  it('rejects text that is not a JSON object', () => {
    expect(() => parseGenerationStats('nope')).toThrow(/not JSON/);
    expect(() => parseGenerationStats('[1]')).toThrow(/expected a JSON object/);
  });
});
