import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { clampTaskOverrides, readTaskDefaults, taskTextWithOverrides } from '../web/src/creature/task-file';
import { CREATURE_TASK_IDS, TASKS, tasksOfCreature } from '../web/src/creature/tasks';

const read = (name: string): string =>
  readFileSync(new URL(`../web/public/creatures/${name}`, import.meta.url), 'utf8');

describe('task files', () => {
  it('every creature task of the picker has a readable task file and its creature file', () => {
    for (const id of CREATURE_TASK_IDS) {
      const d = readTaskDefaults(read(`${id}.task.json`), `${id}.task.json`);
      expect(d.name).toBe(id);
      expect(d.population).toBeGreaterThan(1);
      expect(d.episodeSeconds).toBeGreaterThan(0);
      expect(d.evaluator).toContain('fitness');
      expect(() => JSON.parse(read(`${d.creature}.creature.json`))).not.toThrow();
    }
  });

  it('puts every task in the picker group its file names, with a solved description', () => {
    const groups = new Set<string>();
    for (const t of TASKS) {
      if (t.id === 'xor') continue;
      const d = readTaskDefaults(read(`${t.id}.task.json`), `${t.id}.task.json`);
      expect(d.group, t.id).toBe(t.group);
      expect(d.creature, t.id).toBe(t.creature);
      expect(d.solvedDescription.length, t.id).toBeGreaterThan(20);
      groups.add(d.group);
    }
    expect([...groups].sort()).toEqual(['challenge', 'paper', 'two_stage']);
    expect(tasksOfCreature('quadbot')).toEqual(['quadbot-stand', 'quadbot-walk', 'quadbot-jump', 'quadbot-wave']);
    expect(() =>
      readTaskDefaults(
        '{"name":"x","group":"fun","creature":"y","population":3,"episode_seconds":5,"evaluator":"e"}',
        'g.task.json',
      ),
    ).toThrow(/g\.task\.json: field "group"/);
  });

  it('knows which tasks travel along x (walks and the climb) from their solved criteria', () => {
    const travelling = CREATURE_TASK_IDS.filter((id) => readTaskDefaults(read(`${id}.task.json`), id).travels);
    expect(travelling).toEqual(['spider-walk', 'quadbot-walk', 'spiderbot-walk', 'spider-walk-smooth', 'spider-steps']);
    const task = (all: unknown[]): string =>
      JSON.stringify({ name: 'x', creature: 'y', population: 3, episode_seconds: 5, evaluator: 'e', solved: { all } });
    expect(readTaskDefaults(task([{ type: 'always', slot: 'body.up_y', at_least: 0.5 }]), 't').travels).toBe(false);
    expect(readTaskDefaults(task([{ type: 'gain', slot: 'hips.x', at_least: 1 }]), 't').travels).toBe(true);
    expect(readTaskDefaults(task([]), 't').travels).toBe(false);
  });

  it('reads the paper setups’ sizes', () => {
    const quad = readTaskDefaults(read('quadbot-stand.task.json'), 'q');
    expect([quad.population, quad.episodeSeconds]).toEqual([77, 5]);
    const spider = readTaskDefaults(read('spider-walk.task.json'), 's');
    expect([spider.population, spider.episodeSeconds]).toEqual([84, 10]);
    expect(spider.solvedDescription).toMatch(/forward/);
  });

  it('names the file and field of a problem', () => {
    expect(() =>
      readTaskDefaults(
        '{"name":"x","creature":"y","population":"many","episode_seconds":5,"evaluator":"e"}',
        'x.task.json',
      ),
    ).toThrow(/x\.task\.json: field "population"/);
    expect(() => readTaskDefaults('[', 'bad.task.json')).toThrow(/bad\.task\.json: not valid JSON/);
    expect(() =>
      readTaskDefaults('{"name":"x","creature":"y","population":3.5,"episode_seconds":5,"evaluator":"e"}', 'f'),
    ).toThrow(/whole number/);
  });

  it('keeps the original text when nothing is overridden, else writes the overrides', () => {
    const text = read('quadbot-stand.task.json');
    const d = readTaskDefaults(text, 'q');
    expect(taskTextWithOverrides(text, d, { population: 77, episodeSeconds: 5 }, 'q')).toBe(text);
    const changed = JSON.parse(taskTextWithOverrides(text, d, { population: 12, episodeSeconds: 2 }, 'q')) as Record<
      string,
      unknown
    >;
    expect(changed.population).toBe(12);
    expect(changed.episode_seconds).toBe(2);
    expect(changed.evaluator).toBe(d.evaluator);
  });

  it('clips solved time windows to a shortened episode', () => {
    const text = read('quadbot-stand.task.json');
    const d = readTaskDefaults(text, 'q');
    const short = JSON.parse(taskTextWithOverrides(text, d, { population: 8, episodeSeconds: 1.5 }, 'q')) as {
      solved: { all: Array<{ last_seconds?: number }> };
    };
    for (const c of short.solved.all) if (c.last_seconds !== undefined) expect(c.last_seconds).toBeLessThanOrEqual(1.5);
    const long = JSON.parse(taskTextWithOverrides(text, d, { population: 8, episodeSeconds: 20 }, 'q')) as {
      solved: { all: Array<{ last_seconds?: number }> };
    };
    expect(long.solved.all.map((c) => c.last_seconds)).toEqual(
      (JSON.parse(text) as { solved: { all: Array<{ last_seconds?: number }> } }).solved.all.map((c) => c.last_seconds),
    );
  });

  it('clamps overrides into range', () => {
    expect(clampTaskOverrides({ population: 1, episodeSeconds: 0.1 })).toEqual({ population: 2, episodeSeconds: 0.5 });
    expect(clampTaskOverrides({ population: 12.4, episodeSeconds: 1e9 })).toEqual({
      population: 12,
      episodeSeconds: 600,
    });
  });
});
