/**
 * Options of the farm page in its URL, after `#/farm?`: a link can open a
 * task with a given population, seed, speed and number of environments, and
 * start it. The browser tests and the benchmark use this to keep runs small
 * and to skip clicking; people can share setups with it.
 *
 *   task=quadbot-stand   one of the creature tasks
 *   pop=12               population (2 to 10 000)
 *   episode=2.5          episode length in seconds (0.5 to 600)
 *   seed=7               population seed (0 to 2^32 − 1)
 *   mode=turbo|watch     speed
 *   helpers=2            helper workers per environment (0 to 16; default: the cores)
 *   envs=2               environments side by side at start (1 to 4)
 *   start=1              start evolving as soon as the page is ready
 *   view=off             3D view off (slow machines; the benchmark measures evaluation alone with it)
 *   skin=off             imported creatures drawn as their bodies, not as their model's mesh
 *   from=<payload>       *Evolve from this*: a share link's champion seeds the first population
 *
 * Unknown keys and bad values are reported (the page shows them), never fatal.
 */
import { MAX_HELPERS, type SpeedMode } from '../protocol/views';
import { isPayloadText } from '../share/share-url';
import { EPISODE_SECONDS_RANGE, POPULATION_RANGE } from '../creature/task-file';
import { isCreatureTaskId, type CreatureTaskId } from '../creature/tasks';

/** Most environments the page opens from a link. */
export const MAX_URL_ENVS = 4;

/** What the URL asked for; absent fields keep the page's defaults. */
export interface FarmUrlOptions {
  task?: CreatureTaskId;
  population?: number;
  episodeSeconds?: number;
  seed?: number;
  mode?: SpeedMode;
  helpers?: number;
  envs?: number;
  start: boolean;
  /** False when the URL switches the 3D view off. */
  view: boolean;
  /** False when imported creatures are to be drawn as bodies rather than as their model. */
  skin: boolean;
  /** A share-link payload whose champion seeds the run. */
  from?: string;
}

function numberIn(text: string, min: number, max: number, integer: boolean): number | null {
  if (!/^-?\d+(\.\d+)?$/.test(text)) return null;
  const v = Number(text);
  if (!Number.isFinite(v) || v < min || v > max || (integer && !Number.isInteger(v))) return null;
  return v;
}

/** Parses the query part of a location hash such as `#/farm?task=spider-walk&pop=8`. */
export function parseFarmUrl(hash: string): { options: FarmUrlOptions; problems: string[] } {
  const q = hash.indexOf('?');
  const params = new URLSearchParams(q >= 0 ? hash.slice(q + 1) : '');
  const options: FarmUrlOptions = { start: false, view: true, skin: true };
  const problems: string[] = [];
  const bad = (key: string, value: string, want: string): void => {
    problems.push(`URL option ${key}=${value.slice(0, 40)}: expected ${want}`);
  };
  for (const [key, value] of params) {
    switch (key) {
      case 'task':
        if (isCreatureTaskId(value)) options.task = value;
        else bad(key, value, 'quadbot-stand, spider-walk, spiderbot-stand or humanoid-arm');
        break;
      case 'pop': {
        const v = numberIn(value, POPULATION_RANGE.min, POPULATION_RANGE.max, true);
        if (v === null) bad(key, value, `a whole number from ${POPULATION_RANGE.min} to ${POPULATION_RANGE.max}`);
        else options.population = v;
        break;
      }
      case 'episode': {
        const v = numberIn(value, EPISODE_SECONDS_RANGE.min, EPISODE_SECONDS_RANGE.max, false);
        if (v === null) bad(key, value, `seconds from ${EPISODE_SECONDS_RANGE.min} to ${EPISODE_SECONDS_RANGE.max}`);
        else options.episodeSeconds = v;
        break;
      }
      case 'seed': {
        const v = numberIn(value, 0, 0xffff_ffff, true);
        if (v === null) bad(key, value, 'a whole number from 0 to 4294967295');
        else options.seed = v;
        break;
      }
      case 'mode':
        if (value === 'watch' || value === 'turbo') options.mode = value;
        else bad(key, value, 'watch or turbo');
        break;
      case 'helpers': {
        const v = numberIn(value, 0, MAX_HELPERS, true);
        if (v === null) bad(key, value, `a whole number from 0 to ${MAX_HELPERS}`);
        else options.helpers = v;
        break;
      }
      case 'envs': {
        const v = numberIn(value, 1, MAX_URL_ENVS, true);
        if (v === null) bad(key, value, `a whole number from 1 to ${MAX_URL_ENVS}`);
        else options.envs = v;
        break;
      }
      case 'start':
        options.start = value === '' || value === '1' || value === 'true';
        break;
      case 'view':
        if (value === 'off' || value === '0' || value === 'false') options.view = false;
        else if (value === 'on' || value === '1' || value === 'true') options.view = true;
        else bad(key, value, 'on or off');
        break;
      case 'skin':
        if (value === 'off' || value === '0' || value === 'false') options.skin = false;
        else if (value === 'on' || value === '1' || value === 'true') options.skin = true;
        else bad(key, value, 'on or off');
        break;
      case 'from':
        if (isPayloadText(value)) options.from = value;
        else bad(key, value, 'a share link’s payload (base64url)');
        break;
      default:
        problems.push(
          `URL option ${key.slice(0, 40)} is not known (task, pop, episode, seed, mode, helpers, envs, start, view, skin, from)`,
        );
    }
  }
  return { options, problems };
}
