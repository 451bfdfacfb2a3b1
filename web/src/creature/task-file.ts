/**
 * What the page reads from a task file: the defaults it starts from
 * (population, episode length, evaluator, NEAT overrides, the solved
 * criterion in words), and how it writes the user's task parameters back
 * into the text handed to the engine. The Rust loader is the authority on
 * the format (it validates every field with line:column errors); this reader
 * checks only the fields it uses and names the first bad one, because the
 * file comes from the network. The episode's frames and time step are the
 * engine's (`SimEnvironment.frames()`, `dtSeconds()`), not read here.
 */
import { MAX_FILE_CHARS } from '../protocol/views';

/** The task files' `group` values (rust/sim-wasm/src/files/task.rs, `TaskGroup`). */
export const TASK_FILE_GROUPS = ['paper', 'challenge', 'two_stage'] as const;
export type TaskFileGroup = (typeof TASK_FILE_GROUPS)[number];

function isTaskFileGroup(g: string): g is TaskFileGroup {
  return (TASK_FILE_GROUPS as readonly string[]).includes(g);
}

/** The task fields the page uses. */
export interface TaskDefaults {
  name: string;
  description: string;
  creature: string;
  episodeSeconds: number;
  population: number;
  evaluator: string;
  /** The file's `neat` overrides object (may be empty). */
  neat: Record<string, unknown>;
  solvedDescription: string;
  /** The picker group the file says it belongs to (`paper` when absent). */
  group: TaskFileGroup;
  /**
   * The solved criterion asks for a place along x (a walk or a climb: a
   * condition on some part's `.x`), so the creatures travel: the farm leaves
   * room between its rows and its follow camera keeps to the one furthest
   * along rather than the highest.
   */
  travels: boolean;
}

/** Bounds the page enforces on its own task parameters (the Rust loader's). */
export const POPULATION_RANGE = { min: 2, max: 10_000 } as const;
export const EPISODE_SECONDS_RANGE = { min: 0.5, max: 600 } as const;

type Json = Record<string, unknown>;
const isObject = (v: unknown): v is Json => typeof v === 'object' && v !== null && !Array.isArray(v);

function parseObject(text: string, file: string): Json {
  if (text.length > MAX_FILE_CHARS)
    throw new Error(`${file}: ${text.length} characters is more than the ${MAX_FILE_CHARS} accepted`);
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (err) {
    throw new Error(`${file}: not valid JSON (${err instanceof Error ? err.message : String(err)})`);
  }
  if (!isObject(value)) throw new Error(`${file}: expected a JSON object`);
  return value;
}

function str(o: Json, key: string, file: string, fallback?: string): string {
  const v = o[key];
  if (v === undefined && fallback !== undefined) return fallback;
  if (typeof v !== 'string') throw new Error(`${file}: field "${key}" must be a string`);
  return v;
}

function num(o: Json, key: string, file: string, fallback?: number): number {
  const v = o[key];
  if (v === undefined && fallback !== undefined) return fallback;
  if (typeof v !== 'number' || !Number.isFinite(v) || v <= 0)
    throw new Error(`${file}: field "${key}" must be a positive number`);
  return v;
}

/** Reads a task file's text; throws an Error naming the file and field. */
export function readTaskDefaults(text: string, file: string): TaskDefaults {
  const o = parseObject(text, file);
  const neat = o.neat === undefined ? {} : o.neat;
  if (!isObject(neat)) throw new Error(`${file}: field "neat" must be an object`);
  const solved = o.solved;
  const solvedDescription = isObject(solved) && typeof solved.description === 'string' ? solved.description : '';
  const conditions = isObject(solved) && Array.isArray(solved.all) ? solved.all : [];
  const travels = conditions.some((c) => isObject(c) && typeof c.slot === 'string' && c.slot.endsWith('.x'));
  const group = str(o, 'group', file, 'paper');
  if (!isTaskFileGroup(group))
    throw new Error(
      `${file}: field "group" must be one of ${TASK_FILE_GROUPS.map((g) => `"${g}"`).join(', ')}, not "${group}"`,
    );
  const population = num(o, 'population', file);
  if (!Number.isInteger(population)) throw new Error(`${file}: field "population" must be a whole number`);
  return {
    name: str(o, 'name', file),
    description: str(o, 'description', file, ''),
    creature: str(o, 'creature', file),
    episodeSeconds: num(o, 'episode_seconds', file),
    population,
    evaluator: str(o, 'evaluator', file),
    neat: { ...neat },
    solvedDescription,
    group,
    travels,
  };
}

/** The user's task parameters (those that need a fresh environment). */
export interface TaskOverrides {
  population: number;
  episodeSeconds: number;
}

/**
 * The task text handed to the engine: the original text when nothing is
 * overridden (so the engine's line:column errors point into the real file),
 * else the file with `population` and `episode_seconds` replaced. A shorter
 * episode than a solved condition's time window (`last_seconds`) would be
 * refused by the loader, so such windows are clipped to the episode: the
 * condition then has to hold for the whole (shortened) episode.
 */
export function taskTextWithOverrides(text: string, defaults: TaskDefaults, over: TaskOverrides, file: string): string {
  if (over.population === defaults.population && over.episodeSeconds === defaults.episodeSeconds) return text;
  const o = parseObject(text, file);
  o.population = over.population;
  o.episode_seconds = over.episodeSeconds;
  const solved = o.solved;
  if (isObject(solved) && Array.isArray(solved.all)) {
    for (const c of solved.all) {
      if (isObject(c) && typeof c.last_seconds === 'number' && c.last_seconds > over.episodeSeconds)
        c.last_seconds = over.episodeSeconds;
    }
  }
  return JSON.stringify(o, null, 2);
}

/** Brings a population and an episode length into the accepted ranges (whole creatures). */
export function clampTaskOverrides(over: TaskOverrides): TaskOverrides {
  const clamp = (v: number, lo: number, hi: number, fallback: number): number =>
    Number.isFinite(v) ? Math.min(hi, Math.max(lo, v)) : fallback;
  return {
    population: Math.round(clamp(over.population, POPULATION_RANGE.min, POPULATION_RANGE.max, POPULATION_RANGE.min)),
    episodeSeconds: clamp(over.episodeSeconds, EPISODE_SECONDS_RANGE.min, EPISODE_SECONDS_RANGE.max, 5),
  };
}
