/**
 * The addresses of "Take it home" (issue 9): a share link is the page's own
 * address with everything in the fragment (nothing reaches a server):
 * `#/play?c=<payload>` opens the shared creature view, `#/play?src=<URL>` a
 * run file's champion from elsewhere (`&task=<name>[&seed=N]` for a genome file), either with `&t=<seconds>`
 * holding the replay at that episode time (a still), and `#/farm?task=<name>&from=<payload>`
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

/**
 * Latest `t=` accepted (s): the longest episode a task file may ask for
 * (`EPISODE_SECONDS_RANGE.max` in creature/task-file.ts; not imported, so this
 * pure module stays out of the farm's folder). Past the episode itself is
 * said once the replay is known.
 */
export const MAX_HOLD_SECONDS = 600;

/** What a `#/play?…` fragment asks for; `at`: the `t=` episode time (s) to hold the replay at, null to play it. */
export type PlayRequest =
  | { kind: 'link'; payload: string; at: number | null }
  /** `task`: '' when not given (a run file names its own); `seed`: the genome file's episode seed (0 by default). */
  | { kind: 'file'; src: string; task: string; seed: number; at: number | null }
  | { kind: 'problem'; message: string };

/** `t=` text → seconds (a plain decimal from 0 to MAX_HOLD_SECONDS), or null when it is not one. */
function holdSeconds(text: string): number | null {
  if (!/^\d{1,4}(\.\d{1,6})?$/.test(text)) return null;
  const v = Number(text);
  return v <= MAX_HOLD_SECONDS ? v : null;
}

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
  const tText = raw.get('t');
  const at = tText === undefined ? null : holdSeconds(tText);
  if (tText !== undefined && at === null) {
    return {
      kind: 'problem',
      message: `t=${tText.slice(0, 20)} is not an episode time: give seconds from 0 to ${MAX_HOLD_SECONDS} (e.g. t=1.5).`,
    };
  }
  const c = raw.get('c');
  if (c !== undefined) {
    if (c.length === 0) return { kind: 'problem', message: 'The link has no creature in it (c= is empty).' };
    if (c.length > MAX_PAYLOAD_CHARS)
      return {
        kind: 'problem',
        message: `The link is ${c.length} characters long; at most ${MAX_PAYLOAD_CHARS} are accepted.`,
      };
    return { kind: 'link', payload: c, at };
  }
  const src = raw.get('src');
  if (src !== undefined) {
    let url: string;
    try {
      url = decodeURIComponent(src);
    } catch {
      return { kind: 'problem', message: 'The src= address is not properly encoded.' };
    }
    // blob: is a file dropped on the farm (the page made the address; another site's cannot be read).
    if (!/^(https?:\/\/|blob:https?:\/\/)/i.test(url) && !url.startsWith('/') && !url.startsWith('.')) {
      return {
        kind: 'problem',
        message: `src= must be an http(s) address or a path on this site, not "${url.slice(0, 60)}".`,
      };
    }
    const task = raw.get('task') ?? '';
    if (!/^[a-z0-9-]{0,40}$/.test(task))
      return {
        kind: 'problem',
        message: `task=${task.slice(0, 40)} is not a built-in task name (e.g. task=quadbot-stand).`,
      };
    const seedText = raw.get('seed') ?? '0';
    const seed = /^\d{1,10}$/.test(seedText) ? Number(seedText) : Number.NaN;
    if (!(seed <= 0xffff_ffff))
      return { kind: 'problem', message: `seed=${seedText.slice(0, 20)} is not a whole number from 0 to 4294967295.` };
    return { kind: 'file', src: url, task, seed, at };
  }
  return {
    kind: 'problem',
    message:
      'Nothing to show: open a share link (#/play?c=…), a run file (#/play?src=…) or a genome file (#/play?src=…&task=…).',
  };
}

/**
 * How captions and notes name a champion: "champion of generation 22 (23
 * evaluated)". Generations count from 0, so the champion of generation g is
 * the best of the g + 1 evaluated so far; the farm's tile counts those, and
 * every file name about that champion (or its run) carries g.
 */
export function championOfGeneration(generation: number): string {
  const g = Math.max(0, Math.floor(generation));
  return `champion of generation ${g} (${g + 1} evaluated)`;
}

/** The stem of every file about one champion: `<task>-gen<N>`, N the champion's generation. */
export function championFileStem(task: string, generation: number): string {
  const safe = task.replace(/[^A-Za-z0-9_-]/g, '_').slice(0, 60) || 'creature';
  return `${safe}-gen${Math.max(0, Math.floor(generation))}`;
}
