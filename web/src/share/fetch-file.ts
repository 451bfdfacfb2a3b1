/**
 * Fetching a file a link points to (`#/play?src=<URL>`, issue 9 §1): a run
 * or genome file on someone else's server is untrusted and may be huge, so
 * it is read as a stream and cut off at a fixed size; every way it can fail
 * (offline, a server that does not allow cross-origin reads, 404, too big,
 * not text) is an Error whose message says what probably happened and how
 * to fix it. Pure apart from `fetch`, which tests replace.
 */

/** Largest file the page reads from a link (bytes). */
export const MAX_SRC_BYTES = 16 * 1024 * 1024;

/** The kind of file a link's text is, by its content. */
export type SrcFileKind = 'run' | 'genome';

/** The `format` field a run file starts with (the CLI's and the page's). */
const RUN_FORMAT = 'creature-farm/run';

function mib(bytes: number): string {
  return `${(bytes / (1024 * 1024)).toFixed(bytes < 1024 * 1024 ? 2 : 1)} MiB`;
}

/** `declared`: the size the server announced; else the file is only known to be longer than `max`. */
function tooBig(url: string, max: number, declared?: number): Error {
  const size = declared === undefined ? `more than ${mib(max)}` : mib(declared);
  return new Error(
    `${url} is ${size}; the page reads at most ${mib(max)} from a link. Share a smaller file (a genome file rather than the whole run).`,
  );
}

/** Says why `fetch` itself failed (it gives only "Failed to fetch"): offline, a wrong host, or CORS. */
export function networkFailure(url: string, pageOrigin: string, err: unknown): Error {
  let origin = '';
  let protocol = '';
  try {
    const u = new URL(url, pageOrigin);
    origin = u.origin;
    protocol = u.protocol;
  } catch {
    origin = '';
  }
  const detail = err instanceof Error && err.message ? ` (the browser said: ${err.message})` : '';
  if (origin && origin !== pageOrigin && protocol === 'http:') {
    return new Error(
      `Could not read ${url}${detail}: the page reads files from other sites only over https (its Content-Security-Policy and the browser's mixed-content rule): use an https:// address.`,
    );
  }
  if (origin && origin !== pageOrigin) {
    return new Error(
      `Could not read ${url}${detail}. Most likely the server at ${origin} does not allow other sites to read the file: it must send the header ` +
        `"Access-Control-Allow-Origin: *" (or "${pageOrigin}"); raw.githubusercontent.com and gist files do. Otherwise the address is wrong or you are offline.`,
    );
  }
  return new Error(`Could not read ${url}${detail}: the address is wrong, the server is down, or you are offline.`);
}

/**
 * Fetches `url` as UTF-8 text of at most `maxBytes`: a declared
 * Content-Length over the cap is refused before reading, and the body is
 * read chunk by chunk and abandoned as soon as it passes the cap.
 */
export async function fetchBounded(
  url: string,
  opts: { maxBytes?: number; pageOrigin?: string; fetchImpl?: typeof fetch } = {},
): Promise<string> {
  const maxBytes = opts.maxBytes ?? MAX_SRC_BYTES;
  const pageOrigin = opts.pageOrigin ?? (typeof location === 'undefined' ? 'http://localhost' : location.origin);
  const doFetch = opts.fetchImpl ?? fetch;
  let res: Response;
  try {
    res = await doFetch(url, { credentials: 'omit', redirect: 'follow' });
  } catch (err) {
    throw networkFailure(url, pageOrigin, err);
  }
  if (!res.ok) {
    const hint =
      res.status === 404
        ? 'no file at that address: check the link'
        : res.status === 403
          ? 'the server refuses to give it'
          : 'the server could not give it';
    throw new Error(`${url}: HTTP ${res.status}${res.statusText ? ` ${res.statusText}` : ''} — ${hint}.`);
  }
  const declared = Number(res.headers.get('content-length') ?? '');
  if (Number.isFinite(declared) && declared > maxBytes) {
    await res.body?.cancel().catch(() => undefined);
    throw tooBig(url, maxBytes, declared);
  }
  const body = res.body;
  if (!body) return '';
  const reader = body.getReader();
  const chunks: Uint8Array[] = [];
  let total = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    total += value.byteLength;
    if (total > maxBytes) {
      await reader.cancel().catch(() => undefined);
      throw tooBig(url, maxBytes);
    }
    chunks.push(value);
  }
  const bytes = new Uint8Array(total);
  let at = 0;
  for (const c of chunks) {
    bytes.set(c, at);
    at += c.byteLength;
  }
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    throw new Error(`${url} is not UTF-8 text: a run file (.run.json) or a genome file (.genome.json) is JSON.`);
  }
}

/**
 * Which file `text` is: a run file (its `format` is the run format) or
 * else a genome file; the decoders check the rest. Throws when it is not a
 * JSON object at all.
 */
export function srcFileKind(url: string, text: string): SrcFileKind {
  let v: unknown;
  try {
    v = JSON.parse(text);
  } catch (err) {
    throw new Error(
      `${url} is not JSON (${err instanceof Error ? err.message : String(err)}): expected a .run.json or .genome.json file.`,
    );
  }
  if (typeof v !== 'object' || v === null || Array.isArray(v))
    throw new Error(`${url} is not a JSON object: expected a .run.json or .genome.json file.`);
  return (v as { format?: unknown }).format === RUN_FORMAT ? 'run' : 'genome';
}
