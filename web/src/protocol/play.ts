/**
 * The shared creature view's channel: the play page (`play/play-page.ts`
 * through `workers/play-client.ts`) ↔ its one `play` worker
 * (`workers/play.worker.ts`), which owns the WASM side of a share link:
 *
 * main → play   `play/init` (the compiled module, first, once), then requests
 *               with an id: `play/describe` (what a payload names, no physics),
 *               `play/open` (opens it against the page's built-in files: records
 *               the replay and recomputes the fitness — physics, so never on
 *               the page), `play/genome` (the champion's genome-file JSON),
 *               `play/export` (its replay as `.glb`); `play/open-run` and
 *               `play/open-genome` open a fetched file (`#/play?src=…`) the way
 *               `play/open` opens a link: a run file's champion, or a genome file on
 *               a built-in task.
 * play → main   one answer per request with the same id, or `play/failed`
 *               (`fatal`: the worker's WASM instance trapped and must be replaced).
 *
 * A bad link is a normal answer (`play/failed`, not fatal) with Rust's
 * message saying what is wrong.
 */
import { isCount, isFiniteNumber, isInt, isModule, isNumber, isObject, isText } from './checks';
import {
  isChampionReplay,
  isClipChoice,
  MAX_LINK_CHARS,
  type ChampionReplay,
  type ClipChoice,
  type ExportFps,
} from './env';
import { MAX_MODEL_BYTES } from './import';
import { MAX_FILE_CHARS } from './views';

/** Most characters of a fetched run or genome file the channel carries (the fetch stops at 16 MiB). */
export const MAX_SRC_CHARS = 16 * 1024 * 1024;

/** What `describeShareLink` says of a payload, as the page uses it. */
export interface ShareDescription {
  /** The built-in task file the link names, or null when it embeds its task. */
  taskBuiltin: string | null;
  /** The built-in creature file the link names, or null when embedded. */
  creatureBuiltin: string | null;
  generation: number;
  runSeed: number;
  fitness: number;
  evaluatorEdited: boolean;
  inputs: number;
  outputs: number;
}

/** An opened link: what the view shows. */
export interface SharedView {
  taskName: string;
  generation: number;
  runSeed: number;
  storedFitness: number;
  recomputedFitness: number;
  /** The recomputed fitness has the stored one's bits. */
  fitnessMatches: boolean;
  /** The built-in files are those the link was made with (always true for embedded files). */
  filesMatch: boolean;
  /** Whether a fitness was stored to compare with (a genome file stores none). */
  hasStoredFitness: boolean;
  evaluatorEdited: boolean;
  partShapesJson: string;
  /** The task world's static boxes (`worldShapesJson()`), read by `creature/world-shapes.ts`. */
  worldShapesJson: string;
  dtSeconds: number;
  replay: ChampionReplay;
}

export type MainToPlay =
  | { type: 'play/init'; module: WebAssembly.Module }
  | { type: 'play/describe'; id: number; payload: string }
  | { type: 'play/open'; id: number; payload: string; taskJson: string; creatureJson: string }
  | { type: 'play/genome'; id: number }
  /** With `model` (an imported creature's original model) the clip drives that model's bones; `clip` as `env/export`'s. */
  | { type: 'play/export'; id: number; fps: ExportFps; model?: ArrayBuffer; clip?: ClipChoice }
  | { type: 'play/open-run'; id: number; text: string }
  | { type: 'play/open-genome'; id: number; genomeJson: string; taskJson: string; creatureJson: string; seed: number };

export type PlayToMain =
  | { type: 'play/described'; id: number; description: ShareDescription }
  | { type: 'play/opened'; id: number; view: SharedView }
  | { type: 'play/genome'; id: number; json: string }
  | { type: 'play/export'; id: number; bytes: Uint8Array; note: string }
  | { type: 'play/failed'; id: number; during: string; message: string; fatal: boolean };

const builtinName = (v: unknown): string | null | undefined => {
  if (!isObject(v)) return undefined;
  if (typeof v.builtin === 'string' && /^[a-z0-9][a-z0-9_-]{0,39}$/.test(v.builtin)) return v.builtin;
  if (v.embedded === true) return null;
  return undefined;
};

/** Reads `describeShareLink`'s JSON; throws an Error naming the first field it cannot use. */
export function parseShareDescription(text: string): ShareDescription {
  const v: unknown = JSON.parse(text);
  if (!isObject(v)) throw new Error('the link description is not an object');
  const task = builtinName(v.task);
  const creature = builtinName(v.creature);
  if (task === undefined) throw new Error('the link description names no task');
  if (creature === undefined) throw new Error('the link description names no creature');
  const count = (key: string): number => {
    const x = v[key];
    if (!isCount(x)) throw new Error(`the link description's ${key} is not a count`);
    return x;
  };
  const fitness = v.fitness === null ? Number.NaN : v.fitness;
  if (!isNumber(fitness)) throw new Error('the link description has no fitness');
  return {
    taskBuiltin: task,
    creatureBuiltin: creature,
    generation: count('generation'),
    runSeed: count('runSeed'),
    fitness,
    evaluatorEdited: v.evaluatorEdited === true,
    inputs: count('inputs'),
    outputs: count('outputs'),
  };
}

function isShareDescription(v: unknown): v is ShareDescription {
  return (
    isObject(v) &&
    (v.taskBuiltin === null || isText(v.taskBuiltin, 40)) &&
    (v.creatureBuiltin === null || isText(v.creatureBuiltin, 40)) &&
    isCount(v.generation) &&
    isCount(v.runSeed) &&
    isNumber(v.fitness) &&
    typeof v.evaluatorEdited === 'boolean' &&
    isCount(v.inputs) &&
    isCount(v.outputs)
  );
}

function isSharedView(v: unknown): v is SharedView {
  return (
    isObject(v) &&
    isText(v.taskName, 200) &&
    isCount(v.generation) &&
    isCount(v.runSeed) &&
    isNumber(v.storedFitness) &&
    isNumber(v.recomputedFitness) &&
    typeof v.fitnessMatches === 'boolean' &&
    typeof v.filesMatch === 'boolean' &&
    typeof v.hasStoredFitness === 'boolean' &&
    typeof v.evaluatorEdited === 'boolean' &&
    isText(v.partShapesJson, MAX_FILE_CHARS) &&
    isText(v.worldShapesJson, MAX_FILE_CHARS) &&
    isFiniteNumber(v.dtSeconds) &&
    v.dtSeconds > 0 &&
    isChampionReplay(v.replay)
  );
}

/** Is `v` a message the play worker understands? */
export function isMainToPlay(v: unknown): v is MainToPlay {
  if (!isObject(v)) return false;
  if (v.type === 'play/init') return isModule(v.module);
  if (!isCount(v.id)) return false;
  switch (v.type) {
    case 'play/describe':
      return isText(v.payload, MAX_LINK_CHARS);
    case 'play/open':
      return (
        isText(v.payload, MAX_LINK_CHARS) &&
        isText(v.taskJson, MAX_FILE_CHARS) &&
        isText(v.creatureJson, MAX_FILE_CHARS)
      );
    case 'play/genome':
      return true;
    case 'play/export':
      return (
        (v.fps === 0 || v.fps === 30) &&
        (v.model === undefined || (v.model instanceof ArrayBuffer && v.model.byteLength <= MAX_MODEL_BYTES)) &&
        (v.clip === undefined || isClipChoice(v.clip))
      );
    case 'play/open-run':
      return isText(v.text, MAX_SRC_CHARS);
    case 'play/open-genome':
      return (
        isText(v.genomeJson, MAX_SRC_CHARS) &&
        isText(v.taskJson, MAX_FILE_CHARS) &&
        isText(v.creatureJson, MAX_FILE_CHARS) &&
        isInt(v.seed, 0, 0xffff_ffff)
      );
    default:
      return false;
  }
}

/** Is `v` a message the page understands from the play worker? */
export function isPlayToMain(v: unknown): v is PlayToMain {
  if (!isObject(v) || !isInt(v.id, 0, Number.MAX_SAFE_INTEGER)) return false;
  switch (v.type) {
    case 'play/described':
      return isShareDescription(v.description);
    case 'play/opened':
      return isSharedView(v.view);
    case 'play/genome':
      return typeof v.json === 'string';
    case 'play/export':
      return v.bytes instanceof Uint8Array && isText(v.note, 2000);
    case 'play/failed':
      return typeof v.during === 'string' && typeof v.message === 'string' && typeof v.fatal === 'boolean';
    default:
      return false;
  }
}
