import { describe, expect, it } from 'vitest';
import { formatCount, formatDuration, formatFitness, formatOutput, formatRate } from '../web/src/ui/format';

describe('formatting', () => {
  it('formats fitness with 4 decimals and a dash when unknown', () => {
    expect(formatFitness(3.98766)).toBe('3.9877');
    expect(formatFitness(4)).toBe('4.0000');
    expect(formatFitness(null)).toBe('–');
    expect(formatFitness(Number.NaN)).toBe('–');
  });

  it('groups thousands with thin spaces', () => {
    expect(formatCount(0)).toBe('0');
    expect(formatCount(999)).toBe('999');
    expect(formatCount(12345)).toBe('12\u2009345');
    expect(formatCount(1234567)).toBe('1\u2009234\u2009567');
    expect(formatCount(-4200)).toBe('-4\u2009200');
    expect(formatCount(undefined)).toBe('–');
  });

  it('formats rates by size', () => {
    expect(formatRate(3.14159, 'gen')).toBe('3.14 gen/s');
    expect(formatRate(99.94, 'gen')).toBe('99.9 gen/s');
    expect(formatRate(1520.4, 'gen')).toBe('1\u2009520 gen/s');
    expect(formatRate(-1, 'gen')).toBe('–');
  });

  it('formats outputs and durations', () => {
    expect(formatOutput(0.98765)).toBe('0.988');
    expect(formatOutput(undefined)).toBe('–');
    expect(formatDuration(850)).toBe('850 ms');
    expect(formatDuration(12_345)).toBe('12.3 s');
    expect(formatDuration(245_000)).toBe('4 min 05 s');
    expect(formatDuration(-5)).toBe('–');
  });
});
