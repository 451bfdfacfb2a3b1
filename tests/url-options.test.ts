import { describe, expect, it } from 'vitest';
import { parseFarmUrl } from '../web/src/farm/url-options';

describe('farm URL options', () => {
  it('reads every option', () => {
    const { options, problems } = parseFarmUrl(
      '#/farm?task=spider-walk&pop=12&episode=2.5&seed=7&mode=turbo&helpers=0&envs=2&start=1&view=off&skin=off',
    );
    expect(problems).toEqual([]);
    expect(options).toEqual({
      task: 'spider-walk',
      population: 12,
      episodeSeconds: 2.5,
      seed: 7,
      mode: 'turbo',
      helpers: 0,
      envs: 2,
      start: true,
      view: false,
      skin: false,
    });
  });

  it('has no options without a query', () => {
    expect(parseFarmUrl('#/farm')).toEqual({ options: { start: false, view: true, skin: true }, problems: [] });
    expect(parseFarmUrl('')).toEqual({ options: { start: false, view: true, skin: true }, problems: [] });
  });

  it('reports bad values and unknown keys, keeping the good ones', () => {
    const { options, problems } = parseFarmUrl(
      '#/farm?pop=1&task=robot&seed=-3&mode=fast&colour=red&envs=9&helpers=2.5&episode=abc&start=1&view=maybe&skin=mesh',
    );
    expect(options).toEqual({ start: true, view: true, skin: true });
    expect(problems).toHaveLength(10);
    expect(problems.join('\n')).toMatch(/skin=mesh: expected on or off/);
    expect(problems.join('\n')).toMatch(/pop=1: expected a whole number from 2 to 10000/);
    expect(problems.join('\n')).toMatch(/colour is not known/);
  });
});
