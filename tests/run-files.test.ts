import { describe, expect, it } from 'vitest';
import { NEAT_DEFAULTS } from '../web/src/farm/neat-params';
import { droppedKind, openedRunSettings, peekRunFile, runFileName } from '../web/src/farm/run-files';

describe('run files on the farm page', () => {
  it('names a download by task, seed and the generation it continues from', () => {
    expect(runFileName('quadbot-stand', 3, 10)).toBe('quadbot-stand-seed3-gen10.run.json');
    expect(runFileName('../x y', -1, 2.7)).toBe('___x_y-seed0-gen2.run.json');
  });

  it('tells a dropped run file from a genome file by its name', () => {
    expect(droppedKind('quadbot-stand-seed1-gen3.run.json')).toBe('run');
    expect(droppedKind('CHAMP.GENOME.JSON')).toBe('genome');
    expect(droppedKind('notes.json')).toBe('other');
  });

  it('reads the task and seed before the engine reads the rest', () => {
    expect(
      peekRunFile('a.run.json', '{"format":"creature-farm/run","version":2,"task":"spider-walk","seed":7}'),
    ).toEqual({ task: 'spider-walk', seed: 7 });
    expect(
      peekRunFile('a.run.json', '{"format":"creature-farm/run","task":"spider-walk","seed":4294967297}').seed,
    ).toBe(1);
    expect(() => peekRunFile('a.run.json', '{"format":"x","task":"spider-walk"}')).toThrow(/not a run file/);
    expect(() => peekRunFile('a.run.json', '{"format":"creature-farm/run","task":3}')).toThrow(/"task"/);
    expect(() => peekRunFile('a.run.json', '[]')).toThrow(/not a run file/);
    expect(() => peekRunFile('a.run.json', '{"format":')).toThrow(/not JSON/);
  });

  it('shows an opened run with its own population, episode and NEAT values', () => {
    const taskJson = JSON.stringify({
      name: 'quadbot-stand',
      creature: 'quadbot',
      episode_seconds: 1.5,
      population: 8,
      neat: { add_node_prob: 0.2 },
      evaluator: 'fitness += 1',
    });
    const run = {
      taskJson,
      creatureJson: '{}',
      evaluator: 'fitness += 1',
      neatOverrides: '{"elitism":3,"population_size":9}',
      populationSize: 9,
      generation: 3,
      history: { generations: [], best: [], mean: [], species: [], solvedAt: null },
    };
    const got = openedRunSettings(run, 'a.run.json');
    expect(got?.task).toEqual({ population: 9, episodeSeconds: 1.5 });
    expect(got?.neat.add_node_prob).toBe(0.2);
    expect(got?.neat.elitism).toBe(3);
    expect(got?.neat.weight_mutate_prob).toBe(NEAT_DEFAULTS.weight_mutate_prob);
    expect(openedRunSettings({ ...run, neatOverrides: '' }, 'a.run.json')?.neat.elitism).toBe(NEAT_DEFAULTS.elitism);
    // Texts the panels cannot read leave them as they were.
    expect(openedRunSettings({ ...run, taskJson: '{' }, 'a.run.json')).toBeNull();
  });
});
