import { describe, expect, it, vi } from 'vitest';
import { anyAnswer, PendingRequests } from '../web/src/protocol/rpc';

type Answer = { kind: 'text'; text: string } | { kind: 'count'; n: number };
const text = (a: Answer): string | undefined => (a.kind === 'text' ? a.text : undefined);

describe('the worker request/response client', () => {
  it('gives each request its own id and answers it by that id, in any order', async () => {
    const rpc = new PendingRequests<Answer>();
    const ids: number[] = [];
    const a = rpc.request((id) => ids.push(id), text);
    const b = rpc.request((id) => ids.push(id), text);
    expect(ids).toEqual([1, 2]);
    expect(rpc.size).toBe(2);
    expect(rpc.resolve(2, { kind: 'text', text: 'second' })).toBe(true);
    expect(rpc.resolve(1, { kind: 'text', text: 'first' })).toBe(true);
    await expect(a).resolves.toBe('first');
    await expect(b).resolves.toBe('second');
    expect(rpc.size).toBe(0);
  });

  it('ignores a reply for an unknown id, and a second reply for the same one', async () => {
    const rpc = new PendingRequests<Answer>();
    const p = rpc.request(() => {}, text);
    expect(rpc.resolve(99, { kind: 'text', text: 'forged' })).toBe(false);
    expect(rpc.reject(99, new Error('forged'))).toBe(false);
    expect(rpc.resolve(1, { kind: 'text', text: 'real' })).toBe(true);
    expect(rpc.resolve(1, { kind: 'text', text: 'again' })).toBe(false);
    await expect(p).resolves.toBe('real');
  });

  it('fails a request on an error reply or an answer of the wrong kind', async () => {
    const rpc = new PendingRequests<Answer>();
    const refused = rpc.request(() => {}, text);
    rpc.reject(1, new Error('the engine refused it'));
    await expect(refused).rejects.toThrow('the engine refused it');
    const wrong = rpc.request(() => {}, text, { what: 'the share link' });
    rpc.resolve(2, { kind: 'count', n: 3 });
    await expect(wrong).rejects.toThrow('unexpected answer to the share link');
  });

  it('rejects every pending request on dispose, and a request whose message cannot be sent', async () => {
    const rpc = new PendingRequests<Answer>();
    const all = [rpc.request(() => {}, anyAnswer), rpc.request(() => {}, anyAnswer)];
    rpc.rejectAll(new Error('the worker was stopped'));
    for (const p of all) await expect(p).rejects.toThrow('the worker was stopped');
    expect(rpc.size).toBe(0);
    const unsendable = rpc.request(() => {
      throw new Error('could not be cloned');
    }, anyAnswer);
    await expect(unsendable).rejects.toThrow('could not be cloned');
    expect(rpc.size).toBe(0);
  });

  it('times a request out when asked to, and not once answered', async () => {
    vi.useFakeTimers();
    try {
      const rpc = new PendingRequests<Answer>();
      const slow = rpc.request(() => {}, text, { timeoutMs: 500, what: 'the probe' });
      const quick = rpc.request(() => {}, text, { timeoutMs: 500 });
      rpc.resolve(2, { kind: 'text', text: 'in time' });
      vi.advanceTimersByTime(499);
      expect(rpc.size).toBe(1);
      vi.advanceTimersByTime(1);
      await expect(slow).rejects.toThrow('the probe took longer than 500 ms');
      await expect(quick).resolves.toBe('in time');
      expect(rpc.resolve(1, { kind: 'text', text: 'late' })).toBe(false);
    } finally {
      vi.useRealTimers();
    }
  });
});
