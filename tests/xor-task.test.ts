import { describe, expect, it } from 'vitest';
import {
  firstSolver,
  isCaseRight,
  isXorSolved,
  XOR_CASES,
  XOR_MAX_FITNESS,
  xorFitness,
  xorInputBatch,
} from '../web/src/xor/xor-task';

describe('XOR task', () => {
  it('lays the four cases out row by row', () => {
    expect(Array.from(xorInputBatch())).toEqual([0, 0, 0, 1, 1, 0, 1, 1]);
    expect(XOR_CASES.map((c) => c.target)).toEqual([0, 1, 1, 0]);
  });

  it('scores 4 − Σ error²', () => {
    expect(xorFitness([0, 1, 1, 0])).toBe(XOR_MAX_FITNESS);
    expect(xorFitness([1, 0, 0, 1])).toBe(0);
    expect(xorFitness([0.5, 0.5, 0.5, 0.5])).toBeCloseTo(3, 12);
    // errors 0.1, 0.2, 0.3, 0.4 → 4 − (0.01 + 0.04 + 0.09 + 0.16)
    expect(xorFitness([0.1, 0.8, 0.7, 0.4])).toBeCloseTo(3.7, 6);
  });

  it('rounds each squared error to f32 like the Rust experiment', () => {
    const outs = [0.1, 0.8, 0.7, 0.4].map(Math.fround);
    const f32 = (x: number) => Math.fround(x);
    const expected =
      4 -
      outs.reduce((sum, o, i) => {
        const d = f32(o - (XOR_CASES[i]?.target ?? 0));
        return sum + f32(d * d);
      }, 0);
    expect(xorFitness(outs)).toBe(expected);
    // Differs from the plain f64 formula in the last bits, which is the point.
    const plain = 4 - outs.reduce((sum, o, i) => sum + (o - (XOR_CASES[i]?.target ?? 0)) ** 2, 0);
    expect(xorFitness(outs)).not.toBe(plain);
  });

  it('finds the first solving genome', () => {
    expect(
      firstSolver([
        [0.9, 0.9, 0.9, 0.9],
        [0.1, 0.9, 0.9, 0.1],
        [0, 1, 1, 0],
      ]),
    ).toBe(1);
    expect(firstSolver([[0.9, 0.9, 0.9, 0.9]])).toBe(-1);
  });

  it('gives a broken network no fitness rather than NaN', () => {
    expect(xorFitness([0, Number.NaN, 1, 0])).toBe(0);
    expect(xorFitness([0, Infinity, 1, 0])).toBe(0);
  });

  it('rejects the wrong number of outputs', () => {
    expect(() => xorFitness([0, 1, 1])).toThrow(/expected 4 outputs/);
  });

  it('is solved only when every output is on the right side of 0.5', () => {
    expect(isXorSolved([0.49, 0.51, 0.51, 0.49])).toBe(true);
    expect(isXorSolved([0.49, 0.51, 0.51, 0.5])).toBe(false);
    expect(isXorSolved([0.1, 0.9, 0.4, 0.1])).toBe(false);
    expect(isXorSolved(new Float32Array([0.01, 0.99, 0.98, 0.02]))).toBe(true);
    expect(isXorSolved([0, 1, 1])).toBe(false);
    expect(isCaseRight(0.5, 1)).toBe(false);
    expect(isCaseRight(0.5, 0)).toBe(false);
  });
});
