import { describe, expect, it } from 'vitest';
import {
  championFileStem,
  championOfGeneration,
  evolveFromHash,
  isPayloadText,
  MAX_HOLD_SECONDS,
  MAX_PAYLOAD_CHARS,
  pageAddress,
  parsePlayHash,
  shareUrl,
} from '../web/src/share/share-url';
import { EPISODE_SECONDS_RANGE } from '../web/src/creature/task-file';
import { parseFarmUrl } from '../web/src/farm/url-options';

describe('share links', () => {
  it('builds the link on the page address without its fragment', () => {
    expect(pageAddress('http://h:1/app/?x=1#/farm?pop=8')).toBe('http://h:1/app/?x=1');
    expect(shareUrl('http://h/app/#/farm', 'AbC-_9')).toBe('http://h/app/#/play?c=AbC-_9');
    expect(shareUrl('http://h/app/', 'Q')).toBe('http://h/app/#/play?c=Q');
  });

  it('reads a link back as it stands (no percent-decoding, + kept for the decoder)', () => {
    expect(parsePlayHash('#/play?c=AbC-_9')).toEqual({ kind: 'link', payload: 'AbC-_9', at: null });
    expect(parsePlayHash('#/play?c=a+b')).toEqual({ kind: 'link', payload: 'a+b', at: null });
    expect(parsePlayHash('#/play?c=').kind).toBe('problem');
    expect(parsePlayHash('#/play').kind).toBe('problem');
    expect(parsePlayHash(`#/play?c=${'A'.repeat(MAX_PAYLOAD_CHARS + 1)}`).kind).toBe('problem');
  });

  it('reads a file request with its task', () => {
    expect(parsePlayHash('#/play?src=https%3A%2F%2Fx.org%2Fa.genome.json&task=quadbot-stand')).toEqual({
      kind: 'file',
      src: 'https://x.org/a.genome.json',
      task: 'quadbot-stand',
      seed: 0,
      at: null,
    });
    expect(parsePlayHash('#/play?src=https%3A%2F%2Fx.org%2Fa.genome.json&task=quadbot-stand&seed=7')).toEqual({
      kind: 'file',
      src: 'https://x.org/a.genome.json',
      task: 'quadbot-stand',
      seed: 7,
      at: null,
    });
    // A run file names its task; a genome file without one is said once it is fetched.
    expect(parsePlayHash('#/play?src=https://x.org/a.run.json')).toEqual({
      kind: 'file',
      src: 'https://x.org/a.run.json',
      task: '',
      seed: 0,
      at: null,
    });
    expect(parsePlayHash('#/play?src=https://x.org/a.genome.json&task=../x').kind).toBe('problem');
    expect(parsePlayHash('#/play?src=https://x.org/a.genome.json&task=quadbot-stand&seed=-1').kind).toBe('problem');
    expect(parsePlayHash('#/play?src=https://x.org/a.genome.json&task=quadbot-stand&seed=4294967296').kind).toBe(
      'problem',
    );
    expect(parsePlayHash('#/play?src=javascript:alert(1)&task=quadbot-stand').kind).toBe('problem');
    expect(parsePlayHash('#/play?src=%E0%A4%A&task=x').kind).toBe('problem');
  });

  it('reads t= (the episode time a still holds) with a link or a file, bounded', () => {
    expect(parsePlayHash('#/play?c=AbC&t=0.3')).toEqual({ kind: 'link', payload: 'AbC', at: 0.3 });
    expect(parsePlayHash('#/play?src=https://x.org/a.run.json&t=3')).toEqual({
      kind: 'file',
      src: 'https://x.org/a.run.json',
      task: '',
      seed: 0,
      at: 3,
    });
    expect(parsePlayHash('#/play?t=0&src=/runs/a.run.json')).toMatchObject({ kind: 'file', at: 0 });
    expect(parsePlayHash(`#/play?c=AbC&t=${MAX_HOLD_SECONDS}`)).toMatchObject({ at: MAX_HOLD_SECONDS });
    for (const bad of [
      '',
      '-1',
      '1e3',
      'abc',
      '0x10',
      '1.',
      '.5',
      'NaN',
      'Infinity',
      String(MAX_HOLD_SECONDS + 0.5),
      '1.1234567',
    ]) {
      const r = parsePlayHash(`#/play?c=AbC&t=${bad}`);
      expect(r.kind, `t=${bad}`).toBe('problem');
      if (r.kind === 'problem') expect(r.message).toMatch(/is not an episode time: give seconds from 0 to 600/);
    }
    // No episode is longer than a task file may ask for.
    expect(MAX_HOLD_SECONDS).toBe(EPISODE_SECONDS_RANGE.max);
  });

  it('checks payload text and names files', () => {
    expect(isPayloadText('AbC-_9')).toBe(true);
    expect(isPayloadText('')).toBe(false);
    expect(isPayloadText('a=b')).toBe(false);
    expect(championFileStem('quadbot-stand', 12)).toBe('quadbot-stand-gen12');
    expect(championFileStem('../x y', 1)).toBe('___x_y-gen1');
    // Generations count from 0: the champion of generation 22 is the best of 23.
    expect(championOfGeneration(22)).toBe('champion of generation 22 (23 evaluated)');
    expect(championOfGeneration(0)).toBe('champion of generation 0 (1 evaluated)');
  });

  it('evolve-from fragments round-trip through the farm URL options', () => {
    const hash = evolveFromHash('quadbot-stand', 'AbC-_9');
    const { options, problems } = parseFarmUrl(hash);
    expect(problems).toEqual([]);
    expect(options.task).toBe('quadbot-stand');
    expect(options.from).toBe('AbC-_9');
    expect(parseFarmUrl('#/farm?from=a%20b').problems.length).toBe(1);
  });
});
