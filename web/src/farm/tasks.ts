/**
 * The tasks the playground offers: the four creature tasks of the paper
 * (files in `public/creatures/`) and the XOR teaching demo (its own page).
 * Loading a task fetches its task file and the creature file it names,
 * relative to the page, so the site works from any folder of any host.
 */
import { readTaskDefaults, type TaskDefaults } from './task-file';

/** Identifiers of the creature tasks, as in their file names. */
export type CreatureTaskId = 'spider-walk' | 'humanoid-arm' | 'quadbot-stand' | 'spiderbot-stand';

/** One entry of the task picker. */
export interface TaskEntry {
  id: CreatureTaskId | 'xor';
  title: string;
  /** Which section of the paper it reproduces, or what it teaches. */
  blurb: string;
}

/** The picker's entries, in order. */
export const TASKS: readonly TaskEntry[] = [
  { id: 'quadbot-stand', title: 'Quad bot: stand up', blurb: 'Paper §5.3 — from lying folded to standing.' },
  { id: 'spider-walk', title: 'Spider: walk forward', blurb: 'Paper §5.1 — the 84 walking spiders.' },
  { id: 'spiderbot-stand', title: 'Spider bot: stand up', blurb: 'Paper §5.4 — eight legs, 16 hinges.' },
  { id: 'humanoid-arm', title: 'Humanoid: raise an arm', blurb: 'Paper §5.2 — only the right arm is driven.' },
  { id: 'xor', title: 'XOR teaching demo', blurb: 'NEAT grows a hidden node to compute XOR.' },
];

/** The creature task ids. */
export const CREATURE_TASK_IDS: readonly CreatureTaskId[] = ['quadbot-stand', 'spider-walk', 'spiderbot-stand', 'humanoid-arm'];

/** Is `id` one of the creature tasks? */
export function isCreatureTaskId(id: string): id is CreatureTaskId {
  return (CREATURE_TASK_IDS as readonly string[]).includes(id);
}

/** A task with both of its files loaded and its defaults read. */
export interface LoadedTaskFiles {
  /** The task's name: a built-in task's id, or an imported creature's template (`figure-stand`). */
  id: string;
  /** Both files are the fetched built-ins (share links name them), not an import (links embed them). */
  builtin: boolean;
  taskJson: string;
  creatureJson: string;
  defaults: TaskDefaults;
}

/** Largest file fetched (the Rust loader refuses more than 512 KiB anyway). */
const MAX_FETCH_BYTES = 512 * 1024;

async function fetchText(url: string): Promise<string> {
  const res = await fetch(url);
  if (!res.ok) throw new Error(`${url}: HTTP ${res.status} ${res.statusText}`);
  const text = await res.text();
  if (text.length > MAX_FETCH_BYTES) throw new Error(`${url}: ${text.length} characters is more than the ${MAX_FETCH_BYTES} accepted`);
  return text;
}

/** File names are the task's and creature's names; this keeps a bad name from leaving the folder. */
function safeName(name: string): string {
  if (!/^[a-z0-9][a-z0-9_-]{0,39}$/.test(name)) throw new Error(`"${name}" is not a valid task or creature name`);
  return name;
}

/** Fetches one built-in file (`<name>.task.json` or `<name>.creature.json`) from `creatures/`. */
export function loadBuiltinFile(name: string, kind: 'task' | 'creature', base = 'creatures/'): Promise<string> {
  return fetchText(`${base}${safeName(name)}.${kind}.json`);
}

/** Fetches a task and its creature from `creatures/` (relative to the page). */
export async function loadTaskFiles(id: CreatureTaskId, base = 'creatures/'): Promise<LoadedTaskFiles> {
  const taskJson = await loadBuiltinFile(id, 'task', base);
  const defaults = readTaskDefaults(taskJson, `${id}.task.json`);
  const creatureJson = await loadBuiltinFile(defaults.creature, 'creature', base);
  return { id, builtin: true, taskJson, creatureJson, defaults };
}
