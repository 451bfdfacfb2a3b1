/**
 * What the environment worker reads of a finished generation for the page,
 * apart from running it: the report (the engine's statistics with the
 * worker's timings), the champion's network and gait, and the champion's
 * recorded episode with its network's activations for the replay.
 */
import { POSE_FLOATS } from '../../creature/farm-layout';
import { networkViewFromJson } from '../../neat/genome-view';
import type { ChampionReplay, GenerationReport } from '../../protocol/env';
import { championGaitFromJson, type ChampionGait } from '../../protocol/gait';
import type { NetworkView, SpeedMode } from '../../protocol/views';
import type { SimEnvironment } from '../sim-binding';
import type { SimGenerationStats } from './sim-stats';

/** How the worker evaluated the generation (its timings, helpers and mode). */
export interface GenerationTiming {
  evaluateMs: number;
  busyMs: number;
  advanceMs: number;
  workers: number;
  mode: SpeedMode;
}

/** The `env/generation` report of statistics `s`. */
export function generationReport(s: SimGenerationStats, t: GenerationTiming): GenerationReport {
  return {
    generation: s.generation,
    best: s.best,
    mean: s.mean,
    species: s.species,
    solvedCount: s.solvedCount,
    firstSolvedGeneration: s.firstSolvedGeneration,
    evaluateMs: t.evaluateMs,
    busyMs: t.busyMs,
    advanceMs: t.advanceMs,
    creatureSteps: s.creatureSteps,
    workers: Math.max(1, t.workers),
    mode: t.mode,
  };
}

/**
 * The last finished generation's champion as the diagram and the gait table
 * show it; either is null when it cannot be read (that does not stop
 * evolution: the diagram keeps the last network, the table shows no gait).
 */
export function readChampion(
  env: SimEnvironment,
  generation: number,
): { network: NetworkView | null; gait: ChampionGait | null } {
  let network: NetworkView | null = null;
  try {
    network = networkViewFromJson(env.championJson());
  } catch {
    network = null;
  }
  let gait: ChampionGait | null = null;
  try {
    // One more episode, the champion's, recorded once for this and its replay.
    gait = championGaitFromJson(env.championGaitJson(), generation);
  } catch {
    gait = null;
  }
  return { network, gait };
}

/** Records the champion's episode (and its network's activations) for the page to replay; throws what the engine threw. */
export function recordChampionReplay(
  env: SimEnvironment,
  network: NetworkView | null,
  species: number,
): ChampionReplay {
  const poses = env.recordChampion();
  const partCount = env.partCount();
  const frameCount = partCount > 0 ? Math.floor(poses.length / (partCount * POSE_FLOATS)) : 0;
  const acts = championActivations(env, frameCount, network);
  const floats = frameCount * partCount * POSE_FLOATS;
  return {
    generation: Math.max(0, env.generation() - 1),
    species,
    frameCount,
    partCount,
    poses: poses.length === floats ? poses : poses.slice(0, floats),
    activations: acts.values,
    activationNodes: acts.nodes,
    network,
  };
}

/**
 * The champion's node values per recorded frame, rows in the diagram's node
 * order (championJson's `nodes`). The recording has one more pose frame
 * (frame 0, the start) than network activations; that row is left at zero.
 */
function championActivations(
  env: SimEnvironment,
  frames: number,
  network: NetworkView | null,
): { values: Float32Array; nodes: number[] } {
  if (!network || frames === 0 || network.nodes.length === 0) return { values: new Float32Array(0), nodes: [] };
  const raw = env.championActivations();
  const nodes = network.nodes.map((n) => n.id);
  const rows = raw.length / nodes.length;
  if (!Number.isInteger(rows) || rows < frames - 1 || rows > frames) return { values: new Float32Array(0), nodes: [] };
  if (rows === frames) return { values: raw, nodes };
  const values = new Float32Array(frames * nodes.length);
  values.set(raw, nodes.length);
  return { values, nodes };
}
