/**
 * Run files on the farm page (issue 9 §2): the name *Download run* gives a
 * `.run.json`, the two fields the page reads from one before the engine
 * reads the rest (which task's panels to show, and its seed), and which kind
 * of file was dropped on the page. Decoding and checking the file is Rust's
 * (`SimEnvironment.fromRunFile`, with file, field and line:column errors);
 * this only routes it. Pure, so it is unit-tested.
 */
import { MAX_RUN_FILE_CHARS, type OpenedRun } from '../protocol/env';
import { taskNeatDefaults } from './neat-params';
import { clampTaskOverrides, readTaskDefaults, type TaskOverrides } from '../creature/task-file';

/** What a dropped or picked file is, by its name. */
export type DroppedKind = 'run' | 'genome' | 'other';

/**
 * `<task>-seed<seed>-gen<N>.run.json`: N is the generation of the run's last
 * champion (as in the champion's own file names, `championFileStem`); the
 * file continues from generation N + 1.
 */
export function runFileName(task: string, seed: number, championGeneration: number): string {
  const safe = task.replace(/[^A-Za-z0-9_-]/g, '_').slice(0, 60) || 'run';
  return `${safe}-seed${Math.max(0, Math.floor(seed))}-gen${Math.max(0, Math.floor(championGeneration))}.run.json`;
}

export function droppedKind(name: string): DroppedKind {
  const n = name.toLowerCase();
  if (n.endsWith('.run.json')) return 'run';
  if (n.endsWith('.genome.json')) return 'genome';
  return 'other';
}

/** Largest run file opened (bytes of the file; the text is then at most as many characters). */
export const MAX_RUN_FILE_BYTES = MAX_RUN_FILE_CHARS;

/**
 * The task name and seed of a run file's text, so the page can load that
 * task's panels; throws an Error saying what is missing. The seed is
 * reduced to the page's 32-bit seeds (it only numbers the tab and the next
 * environment; the run continues with the file's own).
 */
export function peekRunFile(name: string, text: string): { task: string; seed: number } {
  let v: unknown;
  try {
    v = JSON.parse(text);
  } catch (err) {
    throw new Error(`${name} is not JSON: ${err instanceof Error ? err.message : String(err)}`);
  }
  if (typeof v !== 'object' || v === null || Array.isArray(v))
    throw new Error(`${name} is not a run file (not a JSON object)`);
  const o = v as Record<string, unknown>;
  if (o.format !== 'creature-farm/run')
    throw new Error(`${name} is not a run file: its "format" is not "creature-farm/run"`);
  if (typeof o.task !== 'string') throw new Error(`${name}: "task" must be the task's name`);
  const seed = typeof o.seed === 'number' && Number.isInteger(o.seed) && o.seed >= 0 ? o.seed % 0x1_0000_0000 : 0;
  return { task: o.task, seed };
}

/**
 * The run parameters and NEAT values an opened run file continues with (its
 * own task text, population and NEAT overrides, which the engine has already
 * accepted), so the panels show what runs rather than the built-in task's
 * defaults; null when the texts cannot be read that way (the panels then
 * keep what they had).
 */
export function openedRunSettings(
  run: OpenedRun,
  file: string,
): { task: TaskOverrides; neat: Record<string, number> } | null {
  try {
    const defaults = readTaskDefaults(run.taskJson, file);
    const parsed: unknown = run.neatOverrides ? JSON.parse(run.neatOverrides) : {};
    const overrides =
      typeof parsed === 'object' && parsed !== null && !Array.isArray(parsed)
        ? (parsed as Record<string, unknown>)
        : {};
    return {
      task: clampTaskOverrides({ population: run.populationSize, episodeSeconds: defaults.episodeSeconds }),
      neat: taskNeatDefaults({ ...defaults.neat, ...overrides }),
    };
  } catch {
    return null;
  }
}
