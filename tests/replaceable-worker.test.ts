import { describe, expect, it } from 'vitest';
import { anyAnswer } from '../web/src/protocol/rpc';
import { ReplaceableWorker } from '../web/src/workers/replaceable-worker';
import { FakeWorker } from './support/fake-worker';

function makeHost() {
  const workers: FakeWorker[] = [];
  const received: unknown[] = [];
  const host = new ReplaceableWorker<string>({
    spawn: () => {
      const w = new FakeWorker();
      workers.push(w);
      return w as unknown as Worker;
    },
    init: (worker) => worker.postMessage({ type: 'init' }),
    onMessage: (data) => received.push(data),
    crashed: (event) => `crashed: ${event.message}`,
  });
  return { host, workers, received };
}

describe('a replaceable worker', () => {
  it('starts on the first request, once, and hands its messages on', async () => {
    const { host, workers, received } = makeHost();
    expect(workers).toHaveLength(0);
    const a = host.request((id) => ({ type: 'job', id }), anyAnswer);
    const b = host.request((id) => ({ type: 'job', id }), anyAnswer);
    expect(workers).toHaveLength(1);
    expect(workers[0]?.sent).toEqual([{ type: 'init' }, { type: 'job', id: 1 }, { type: 'job', id: 2 }]);
    workers[0]?.reply('hello');
    expect(received).toEqual(['hello']);
    host.pending.resolve(2, 'two');
    host.pending.resolve(1, 'one');
    await expect(a).resolves.toBe('one');
    await expect(b).resolves.toBe('two');
  });

  it('fails what is in flight when the worker crashes, and starts a new one on the next request', async () => {
    const { host, workers } = makeHost();
    const lost = host.request((id) => ({ id }), anyAnswer);
    let prevented = false;
    workers[0]?.onerror?.({
      message: 'out of memory',
      preventDefault: () => (prevented = true),
    } as unknown as ErrorEvent);
    await expect(lost).rejects.toThrow('crashed: out of memory');
    expect(prevented).toBe(true);
    expect(workers[0]?.terminated).toBe(true);
    void host.request((id) => ({ id }), anyAnswer).catch(() => {});
    expect(workers).toHaveLength(2);
    expect(workers[1]?.sent[0]).toEqual({ type: 'init' });
  });

  it('fails what is in flight when stopped', async () => {
    const { host, workers } = makeHost();
    host.start();
    const pending = host.request((id) => ({ id }), anyAnswer);
    host.stop('closed');
    await expect(pending).rejects.toThrow('closed');
    expect(workers[0]?.terminated).toBe(true);
  });
});
