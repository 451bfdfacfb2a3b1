/**
 * The addresses of "Take it home" (issue 9): a share link is the page's own
 * address with everything in the fragment (nothing reaches a server):
 * `#/play?c=<payload>` opens the shared creature view, `#/play?src=<URL>&task=<name>`
 * replays a genome file from elsewhere, and `#/farm?task=<name>&from=<payload>`
 * starts a run seeded from a shared champion. Building and reading them is
 * pure, so it is unit-tested; the payload itself is Rust's (base64url).
 */

/** Longest payload accepted from a URL (a link is meant to be a few thousand characters). */
export const MAX_PAYLOAD_CHARS = 64 * 1024;

/** Is `text` shaped like a payload (base64url, no padding, bounded)? The decoder checks the rest. */
export function isPayloadText(text: string): boolean {
  return text.length > 0 && text.length <= MAX_PAYLOAD_CHARS && /^[A-Za-z0-9_-]+$/.test(text);
}

/** The page address without its fragment (`https://host/path/?q#x` → `https://host/path/?q`). */
export function pageAddress(href: string): string {
  const i = href.indexOf('#');
  return i >= 0 ? href.slice(0, i) : href;
}

/** The share link for `payload`, on the page at `href`. */
export function shareUrl(href: string, payload: string): string {
  return `${pageAddress(href)}#/play?c=${payload}`;
}

/** The farm's fragment for *Evolve from this*. */
export function evolveFromHash(task: string, payload: string): string {
  return `#/farm?task=${encodeURIComponent(task)}&from=${payload}`;
}

/** What a `#/play?…` fragment asks for. */
export type PlayRequest =
  | { kind: 'link'; payload: string }
  | { kind: 'file'; src: string; task: string }
  | { kind: 'problem'; message: string };

/**
 * Reads a `#/play?…` fragment. The payload is taken as it stands (not
 * percent-decoded: base64url needs none, and a `+` must stay a problem for
 * the decoder to name rather than become a space).
 */
export function parsePlayHash(hash: string): PlayRequest {
  const q = hash.indexOf('?');
  const query = q >= 0 ? hash.slice(q + 1) : '';
  const raw = new Map<string, string>();
  for (const part of query.split('&')) {
    if (!part) continue;
    const eq = part.indexOf('=');
    const key = eq >= 0 ? part.slice(0, eq) : part;
    if (!raw.has(key)) raw.set(key, eq >= 0 ? part.slice(eq + 1) : '');
  }
  const c = raw.get('c');
  if (c !== undefined) {
    if (c.length === 0) return { kind: 'problem', message: 'The link has no creature in it (c= is empty).' };
    if (c.length > MAX_PAYLOAD_CHARS) return { kind: 'problem', message: `The link is ${c.length} characters long; at most ${MAX_PAYLOAD_CHARS} are accepted.` };
    return { kind: 'link', payload: c };
  }
  const src = raw.get('src');
  if (src !== undefined) {
    let url: string;
    try {
      url = decodeURIComponent(src);
    } catch {
      return { kind: 'problem', message: 'The src= address is not properly encoded.' };
    }
    if (!/^https?:\/\//i.test(url) && !url.startsWith('/') && !url.startsWith('.')) {
      return { kind: 'problem', message: `src= must be an http(s) address or a path on this site, not "${url.slice(0, 60)}".` };
    }
    const task = raw.get('task') ?? '';
    if (!task) return { kind: 'problem', message: 'A genome file needs the task it was evolved on: add task=<name> (e.g. task=quadbot-stand).' };
    return { kind: 'file', src: url, task: decodeURIComponent(task) };
  }
  return { kind: 'problem', message: 'Nothing to show: open a share link (#/play?c=…) or a genome file (#/play?src=…&task=…).' };
}

/** The stem of every file about one champion: `<task>-gen<N>`. */
export function championFileStem(task: string, generation: number): string {
  const safe = task.replace(/[^A-Za-z0-9_-]/g, '_').slice(0, 60) || 'creature';
  return `${safe}-gen${Math.max(0, Math.floor(generation))}`;
}
