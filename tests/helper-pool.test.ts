import { describe, expect, it } from 'vitest';
import type { EnvToHelper } from '../web/src/protocol/helper';
import { HelperPool, type GenomeChunk, type HelperWorker } from '../web/src/workers/env/helper-pool';
import { FakeWorker } from './support/fake-worker';

/** A helper worker that answers when the test says. */
class FakeHelper extends FakeWorker<EnvToHelper> implements HelperWorker {
  /** The chunks sent and not answered yet. */
  get jobs(): Array<Extract<EnvToHelper, { type: 'helper/evaluate' }>> {
    return this.sent.filter(
      (m): m is Extract<EnvToHelper, { type: 'helper/evaluate' }> => m.type === 'helper/evaluate',
    );
  }
  /** Answers its `i`-th chunk with fitness = genome index. */
  answer(i: number): void {
    const job = this.jobs[i];
    if (!job) throw new Error(`no chunk ${i}`);
    const fitness = new Float64Array(job.count).map((_, k) => job.start + k);
    this.reply({
      type: 'helper/result',
      job: job.job,
      start: job.start,
      fitness,
      flags: new Uint8Array(job.count),
      ms: 1,
    });
  }
}

function makePool(count: number): { pool: HelperPool; helpers: FakeHelper[] } {
  const helpers: FakeHelper[] = [];
  const pool = new HelperPool(count, {} as WebAssembly.Module, 'task', 'creature', 'evaluator', () => {
    const h = new FakeHelper();
    helpers.push(h);
    return h;
  });
  return { pool, helpers };
}

async function readyPool(count: number): Promise<{ pool: HelperPool; helpers: FakeHelper[] }> {
  const made = makePool(count);
  made.helpers.forEach((h, index) => h.reply({ type: 'helper/ready', index }));
  await made.pool.ready();
  return made;
}

const chunks = (sizes: number[]): GenomeChunk[] => {
  let start = 0;
  return sizes.map((n) => {
    const c = { start, end: start + n, genomes: new Uint8Array(n) };
    start += n;
    return c;
  });
};

describe('the helper pool', () => {
  it('loads the task on every helper and is ready once all have answered', async () => {
    const { pool, helpers } = makePool(2);
    expect(helpers.map((h) => h.sent[0])).toMatchObject([
      { type: 'helper/init', taskJson: 'task', creatureJson: 'creature', evaluator: 'evaluator', index: 0 },
      { type: 'helper/init', index: 1 },
    ]);
    let ready = false;
    void pool.ready().then(() => (ready = true));
    helpers[0]?.reply({ type: 'helper/ready', index: 0 });
    await Promise.resolve();
    expect(ready).toBe(false);
    helpers[1]?.reply({ type: 'helper/ready', index: 1 });
    await pool.ready();
    expect(pool.size).toBe(2);
  });

  it('hands chunks to whichever helper is free, two at a time, and reports each with its start', async () => {
    const { pool, helpers } = await readyPool(2);
    const [a, b] = helpers as [FakeHelper, FakeHelper];
    const results: number[] = [];
    const done = pool.run(chunks([2, 2, 2, 2, 2, 2]), 9, (start, fitness) => {
      expect(fitness[0]).toBe(start);
      results.push(start);
    });
    expect(a.jobs.map((j) => j.start)).toEqual([0, 2]);
    expect(b.jobs.map((j) => j.start)).toEqual([4, 6]);
    expect(a.jobs[0]?.seed).toBe(9);
    // b is quicker: it gets the next chunks while a is still busy with its first.
    b.answer(0);
    expect(b.jobs.map((j) => j.start)).toEqual([4, 6, 8]);
    b.answer(1);
    b.answer(2);
    expect(b.jobs.map((j) => j.start)).toEqual([4, 6, 8, 10]);
    a.answer(0);
    a.answer(1);
    b.answer(3);
    await done;
    expect(results.sort((x, y) => x - y)).toEqual([0, 2, 4, 6, 8, 10]);
    // An answer to no chunk of this run is ignored.
    a.reply({
      type: 'helper/result',
      job: 999,
      start: 0,
      fitness: new Float64Array(1),
      flags: new Uint8Array(1),
      ms: 1,
    });
  });

  it('keeps only the active helpers busy', async () => {
    const { pool, helpers } = await readyPool(3);
    pool.setActive(1);
    expect(pool.activeCount).toBe(1);
    const done = pool.run(chunks([1, 1, 1]), 0, () => {});
    // One at a time near the tail: a second chunk held would keep another helper idle (were it active).
    expect(helpers.map((h) => h.jobs.length)).toEqual([1, 0, 0]);
    helpers[0]?.answer(0);
    expect(helpers.map((h) => h.jobs.length)).toEqual([2, 0, 0]);
    helpers[0]?.answer(1);
    helpers[0]?.answer(2);
    await done;
  });

  it('sends a changed evaluator to every helper', async () => {
    const { pool, helpers } = await readyPool(2);
    pool.setEvaluator('new one');
    expect(helpers.map((h) => h.sent.at(-1))).toEqual([
      { type: 'helper/evaluator', source: 'new one' },
      { type: 'helper/evaluator', source: 'new one' },
    ]);
  });

  it('fails the run and breaks for good when a helper traps', async () => {
    const { pool, helpers } = await readyPool(2);
    const done = pool.run(chunks([1, 1]), 0, () => {});
    helpers[1]?.reply({ type: 'helper/error', job: 1, during: 'evaluating', message: 'unreachable', fatal: true });
    await expect(done).rejects.toThrow('evaluating: unreachable');
    expect(pool.broken).toBe(true);
    await expect(pool.run(chunks([1]), 0, () => {})).rejects.toThrow('unreachable');
  });

  it('refuses a message of unknown shape and a worker that fails to start', async () => {
    const odd = makePool(1);
    odd.helpers[0]?.reply({ type: 'helper/what' });
    await expect(odd.pool.ready()).rejects.toThrow('unknown shape');
    const crashed = makePool(1);
    const waiting = crashed.pool.ready();
    crashed.helpers[0]?.onerror?.({ message: '', preventDefault: () => {} } as ErrorEvent);
    await expect(waiting).rejects.toThrow('helper worker 0 failed: it could not start');
  });

  it('stops every helper on terminate, rejecting the run under way', async () => {
    const { pool, helpers } = await readyPool(2);
    const done = pool.run(chunks([1, 1]), 0, () => {});
    pool.terminate();
    await expect(done).rejects.toThrow('the helper workers were stopped');
    expect(helpers.every((h) => h.terminated)).toBe(true);
    expect(pool.size).toBe(0);
  });
});
