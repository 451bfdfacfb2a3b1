import { describe, expect, it } from 'vitest';
import { championFileStem, evolveFromHash, isPayloadText, MAX_PAYLOAD_CHARS, pageAddress, parsePlayHash, shareUrl } from '../web/src/share/share-url';
import { parseFarmUrl } from '../web/src/farm/url-options';

describe('share links', () => {
  it('builds the link on the page address without its fragment', () => {
    expect(pageAddress('http://h:1/app/?x=1#/farm?pop=8')).toBe('http://h:1/app/?x=1');
    expect(shareUrl('http://h/app/#/farm', 'AbC-_9')).toBe('http://h/app/#/play?c=AbC-_9');
    expect(shareUrl('http://h/app/', 'Q')).toBe('http://h/app/#/play?c=Q');
  });

  it('reads a link back as it stands (no percent-decoding, + kept for the decoder)', () => {
    expect(parsePlayHash('#/play?c=AbC-_9')).toEqual({ kind: 'link', payload: 'AbC-_9' });
    expect(parsePlayHash('#/play?c=a+b')).toEqual({ kind: 'link', payload: 'a+b' });
    expect(parsePlayHash('#/play?c=').kind).toBe('problem');
    expect(parsePlayHash('#/play').kind).toBe('problem');
    expect(parsePlayHash(`#/play?c=${'A'.repeat(MAX_PAYLOAD_CHARS + 1)}`).kind).toBe('problem');
  });

  it('reads a file request with its task', () => {
    expect(parsePlayHash('#/play?src=https%3A%2F%2Fx.org%2Fa.genome.json&task=quadbot-stand')).toEqual({ kind: 'file', src: 'https://x.org/a.genome.json', task: 'quadbot-stand', seed: 0 });
    expect(parsePlayHash('#/play?src=https%3A%2F%2Fx.org%2Fa.genome.json&task=quadbot-stand&seed=7')).toEqual({ kind: 'file', src: 'https://x.org/a.genome.json', task: 'quadbot-stand', seed: 7 });
    // A run file names its task; a genome file without one is said once it is fetched.
    expect(parsePlayHash('#/play?src=https://x.org/a.run.json')).toEqual({ kind: 'file', src: 'https://x.org/a.run.json', task: '', seed: 0 });
    expect(parsePlayHash('#/play?src=https://x.org/a.genome.json&task=../x').kind).toBe('problem');
    expect(parsePlayHash('#/play?src=https://x.org/a.genome.json&task=quadbot-stand&seed=-1').kind).toBe('problem');
    expect(parsePlayHash('#/play?src=https://x.org/a.genome.json&task=quadbot-stand&seed=4294967296').kind).toBe('problem');
    expect(parsePlayHash('#/play?src=javascript:alert(1)&task=quadbot-stand').kind).toBe('problem');
    expect(parsePlayHash('#/play?src=%E0%A4%A&task=x').kind).toBe('problem');
  });

  it('checks payload text and names files', () => {
    expect(isPayloadText('AbC-_9')).toBe(true);
    expect(isPayloadText('')).toBe(false);
    expect(isPayloadText('a=b')).toBe(false);
    expect(championFileStem('quadbot-stand', 12)).toBe('quadbot-stand-gen12');
    expect(championFileStem('../x y', 1)).toBe('___x_y-gen1');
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
