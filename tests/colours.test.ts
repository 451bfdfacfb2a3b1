import { describe, expect, it } from 'vitest';
import { mixRgb, parseHexColour, speciesCss, speciesHue, speciesRgb } from '../web/src/ui/colours';

describe('species colours', () => {
  it('are stable per id and spread apart for neighbouring ids', () => {
    // Stable: the conversions share one scratch colour, and neither the colour asked for
    // nor one handed out earlier changes with the calls between.
    const first = speciesRgb(7);
    const copy = [...first];
    speciesRgb(3);
    parseHexColour('#ff0000');
    expect(first).toEqual(copy);
    expect(speciesRgb(7)).toEqual(copy);
    expect(speciesRgb(8)).not.toEqual(copy);
    // Pinned: a shared link must show the same colours next year.
    speciesRgb(7).forEach((c, i) => expect(c).toBeCloseTo([0.5651, 0.2872, 0.8328][i] as number, 4));
    for (let id = 0; id < 20; id += 1) {
      const d = Math.abs(speciesHue(id) - speciesHue(id + 1));
      expect(Math.min(d, 360 - d)).toBeGreaterThan(60);
      expect(speciesHue(id)).toBeGreaterThanOrEqual(0);
      expect(speciesHue(id)).toBeLessThan(360);
    }
    expect(speciesCss(3)).toMatch(/^hsl\(/);
  });

  it('convert HSL and hex correctly', () => {
    // hsl(0.0 62% 56%) and hsl(137.5 62% 56%): the first two species, as CSS would draw them.
    expect(speciesCss(0)).toBe('hsl(28.0 62% 56%)');
    expect(speciesRgb(0).map((v) => Math.round(v * 255))).toEqual([212, 138, 73]);
    expect(speciesCss(7, 0.5)).toBe('hsl(270.6 62% 56% / 0.5)');
    expect(parseHexColour('#ff8000')).toEqual([1, 128 / 255, 0]);
    expect(parseHexColour('orange')).toEqual([0.6, 0.6, 0.6]);
    expect(mixRgb([0, 0, 0], [1, 1, 1], 0.25)).toEqual([0.25, 0.25, 0.25]);
  });
});
