import { describe, expect, it } from 'vitest';
import { fetchBounded, networkFailure, srcFileKind } from '../web/src/share/fetch-file';

const PAGE = 'https://farm.example';

/** A fetch that answers with `body` streamed in `chunk`-byte pieces, counting what was read. */
function serving(
  body: Uint8Array,
  init: ResponseInit = {},
  chunk = 1024,
): { fetchImpl: typeof fetch; pulled: () => number } {
  let pulled = 0;
  const fetchImpl = (async () => {
    let at = 0;
    const stream = new ReadableStream<Uint8Array>({
      pull(controller) {
        if (at >= body.length) return controller.close();
        const piece = body.subarray(at, at + chunk);
        at += piece.length;
        pulled += piece.length;
        controller.enqueue(piece);
      },
    });
    return new Response(stream, init);
  }) as typeof fetch;
  return { fetchImpl, pulled: () => pulled };
}

describe('fetching a file from a link', () => {
  it('reads a file under the cap', async () => {
    const text = JSON.stringify({ format: 'creature-farm/run', n: 'é'.repeat(3000) });
    const { fetchImpl } = serving(new TextEncoder().encode(text));
    await expect(fetchBounded(`${PAGE}/a.run.json`, { fetchImpl, pageOrigin: PAGE })).resolves.toBe(text);
  });

  it('stops reading as soon as an undeclared body passes the cap', async () => {
    const { fetchImpl, pulled } = serving(new Uint8Array(1_000_000), {}, 4096);
    await expect(
      fetchBounded('https://x.org/big.json', { fetchImpl, maxBytes: 10_000, pageOrigin: PAGE }),
    ).rejects.toThrow(/more than 0.01 MiB; the page reads at most 0.01 MiB/);
    expect(pulled()).toBeLessThan(20_000);
  });

  it('refuses a declared Content-Length over the cap before reading', async () => {
    const { fetchImpl, pulled } = serving(new Uint8Array(50_000), { headers: { 'content-length': '50000' } });
    await expect(
      fetchBounded('https://x.org/big.json', { fetchImpl, maxBytes: 10_000, pageOrigin: PAGE }),
    ).rejects.toThrow(/is 0.05 MiB/);
    // Only the stream's own first pull (one 1024-byte piece) happens; the body is never read.
    expect(pulled()).toBeLessThanOrEqual(1024);
  });

  it('says what an HTTP error means', async () => {
    const { fetchImpl } = serving(new Uint8Array(0), { status: 404, statusText: 'Not Found' });
    await expect(fetchBounded('https://x.org/gone.json', { fetchImpl, pageOrigin: PAGE })).rejects.toThrow(
      /HTTP 404 Not Found — no file at that address/,
    );
  });

  it('explains a failed cross-origin fetch as CORS and a same-origin one as an address or network problem', async () => {
    const failing = (async () => {
      throw new TypeError('Failed to fetch');
    }) as typeof fetch;
    await expect(
      fetchBounded('https://elsewhere.org/a.json', { fetchImpl: failing, pageOrigin: PAGE }),
    ).rejects.toThrow(/Access-Control-Allow-Origin/);
    expect(networkFailure('/runs/a.json', PAGE, new TypeError('Failed to fetch')).message).toMatch(
      /address is wrong, the server is down, or you are offline/,
    );
    expect(networkFailure('http://elsewhere.org/a.json', PAGE, new TypeError('Failed to fetch')).message).toMatch(
      /only over https/,
    );
  });

  it('refuses bytes that are not UTF-8', async () => {
    const { fetchImpl } = serving(new Uint8Array([0xff, 0xfe, 0x00]));
    await expect(fetchBounded(`${PAGE}/a.json`, { fetchImpl, pageOrigin: PAGE })).rejects.toThrow(/not UTF-8/);
  });

  it('tells run files from genome files by their format field', () => {
    expect(srcFileKind('a', '{"format":"creature-farm/run","version":2}')).toBe('run');
    expect(srcFileKind('a', '{"nodes":[],"connections":[]}')).toBe('genome');
    expect(() => srcFileKind('a', '[1]')).toThrow(/not a JSON object/);
    expect(() => srcFileKind('a', '{"a":')).toThrow(/not JSON/);
  });
});
