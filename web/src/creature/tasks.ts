/**
 * The tasks the playground offers, in the picker's groups: the paper's
 * four creature tasks (its reproduction), challenge tasks whose first
 * generation does not solve them, so evolution's progress is visible, and a
 * two-stage task meant to start from another task's champion (files in
 * `public/creatures/`, each with a `group` and `creature` field the tests
 * check against this list), plus the XOR teaching demo (its own page).
 * Loading a task fetches its task file and the creature file it names,
 * relative to the page, so the site works from any folder of any host.
 */
import { readTaskDefaults, type TaskDefaults, type TaskFileGroup } from './task-file';

/** Identifiers of the creature tasks, as in their file names. */
export type CreatureTaskId =
  | 'spider-walk'
  | 'humanoid-arm'
  | 'quadbot-stand'
  | 'spiderbot-stand'
  | 'quadbot-walk'
  | 'spiderbot-walk'
  | 'spider-walk-smooth'
  | 'spider-steps'
  | 'humanoid-stand'
  | 'quadbot-jump'
  | 'quadbot-wave';

/** The picker's groups, as in the task files' `group` field; `demo` is for pages that are not task files. */
export type TaskGroup = TaskFileGroup | 'demo';

/** Headings of the picker's groups, in order. */
export const TASK_GROUP_TITLES: Readonly<Record<TaskGroup, string>> = {
  paper: 'Paper experiments',
  challenge: 'Challenges (need evolution)',
  two_stage: 'Evolve on top (start from a champion)',
  demo: 'Demos',
};

/** One entry of the task picker. */
export interface TaskEntry {
  id: CreatureTaskId | 'xor';
  title: string;
  group: TaskGroup;
  /** Which section of the paper it reproduces, or what it teaches. */
  blurb: string;
  /** The creature file its task file names ('' for the demo): *Evolve from this* offers the tasks of the same creature. */
  creature: string;
}

/** The picker's entries, in order. */
export const TASKS: readonly TaskEntry[] = [
  {
    id: 'quadbot-stand',
    group: 'paper',
    title: 'Quad bot: stand up',
    blurb: 'Paper §5.3 — from lying folded to standing.',
    creature: 'quadbot',
  },
  {
    id: 'spider-walk',
    group: 'paper',
    title: 'Spider: walk forward',
    blurb: 'Paper §5.1 — the 84 walking spiders.',
    creature: 'spider',
  },
  {
    id: 'spiderbot-stand',
    group: 'paper',
    title: 'Spider bot: stand up',
    blurb: 'Paper §5.4 — eight legs, 16 hinges.',
    creature: 'spiderbot',
  },
  {
    id: 'humanoid-arm',
    group: 'paper',
    title: 'Humanoid: raise an arm',
    blurb: 'Paper §5.2 — only the right arm is driven.',
    creature: 'humanoid',
  },
  {
    id: 'quadbot-walk',
    group: 'challenge',
    title: 'Quad bot: walk 3 m',
    blurb: 'Challenge — get up and walk a 1 m lane.',
    creature: 'quadbot',
  },
  {
    id: 'spiderbot-walk',
    group: 'challenge',
    title: 'Spider bot: walk 3 m',
    blurb: 'Challenge — eight legs down a 1 m lane.',
    creature: 'spiderbot',
  },
  {
    id: 'spider-walk-smooth',
    group: 'challenge',
    title: 'Spider: walk, not scurry',
    blurb: 'Challenge — 2 m in slow steps.',
    creature: 'spider',
  },
  {
    id: 'spider-steps',
    group: 'challenge',
    title: 'Spider: climb the steps',
    blurb: 'Challenge — five low steps onto a landing.',
    creature: 'spider',
  },
  {
    id: 'quadbot-jump',
    group: 'challenge',
    title: 'Quad bot: jump',
    blurb: 'Challenge — all four feet off the ground, land standing.',
    creature: 'quadbot',
  },
  {
    id: 'humanoid-stand',
    group: 'challenge',
    title: 'Humanoid: keep balance',
    blurb: 'Challenge — every joint driven, perturbed start.',
    creature: 'humanoid',
  },
  {
    id: 'quadbot-wave',
    group: 'two_stage',
    title: 'Quad bot: wave (from a stand)',
    blurb: 'Two-stage — start from a stand champion, lift the front-right leg.',
    creature: 'quadbot',
  },
  {
    id: 'xor',
    group: 'demo',
    title: 'XOR teaching demo',
    blurb: 'NEAT grows a hidden node to compute XOR.',
    creature: '',
  },
];

/** The creature task ids, in picker order. */
export const CREATURE_TASK_IDS: readonly CreatureTaskId[] = TASKS.flatMap((t) => (t.id === 'xor' ? [] : [t.id]));

/** The creature tasks of `creature`, in picker order (where a champion of that creature can go on evolving). */
export function tasksOfCreature(creature: string): CreatureTaskId[] {
  return TASKS.flatMap((t) => (t.id !== 'xor' && t.creature === creature ? [t.id] : []));
}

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
  if (text.length > MAX_FETCH_BYTES)
    throw new Error(`${url}: ${text.length} characters is more than the ${MAX_FETCH_BYTES} accepted`);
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
