/**
 * The shared creature view's worker: its own WASM instance holding at most
 * one opened link (`SharedCreature`). Opening a link records the replay and
 * recomputes the fitness, which runs physics, so it happens here and never
 * on the page; describing a link does not, but stays here too so the page
 * keeps no WASM of its own. Messages are in `protocol/play.ts`.
 */
import { networkViewFromJson } from '../neat/genome-view';
import { EXPORT_TOLERANCE, exportNoteOf } from '../protocol/env';
import {
  isMainToPlay,
  parseShareDescription,
  type MainToPlay,
  type PlayToMain,
  type SharedView,
} from '../protocol/play';
import type { NetworkView } from '../protocol/views';
import { describeShareLink, instantiate, SharedCreature } from './sim-binding';
import { describeFailure } from './worker-kit';

declare const self: DedicatedWorkerGlobalScope;

let ready: Promise<void> | null = null;
let poisoned = false;
let shared: SharedCreature | null = null;

function post(msg: PlayToMain, transfer: Transferable[] = []): void {
  self.postMessage(msg, transfer);
}

/** The champion's network for the replay's record (null if its JSON cannot be read). */
function network(s: SharedCreature): NetworkView | null {
  try {
    return networkViewFromJson(s.championJson());
  } catch {
    return null;
  }
}

/** Opens a link or file with `make`, keeping it for Download and Export (the last one open is freed). */
function open(make: () => SharedCreature, evaluatorEdited: boolean): SharedView {
  shared?.free();
  shared = null;
  const s = make();
  shared = s;
  const partCount = s.partCount;
  const all = s.poses();
  const frameCount = partCount > 0 ? Math.floor(all.length / (partCount * 7)) : 0;
  const poses = all.length === frameCount * partCount * 7 ? all : all.slice(0, frameCount * partCount * 7);
  return {
    taskName: s.taskName,
    generation: s.generation,
    runSeed: s.runSeed,
    storedFitness: s.storedFitness,
    recomputedFitness: s.recomputedFitness,
    fitnessMatches: s.fitnessMatches,
    filesMatch: s.filesMatch,
    hasStoredFitness: s.hasStoredFitness,
    evaluatorEdited,
    partShapesJson: s.partShapesJson(),
    worldShapesJson: s.worldShapesJson(),
    dtSeconds: s.dtSeconds,
    replay: {
      generation: s.generation,
      species: 0,
      frameCount,
      partCount,
      poses,
      activations: new Float32Array(0),
      activationNodes: [],
      network: network(s),
    },
  };
}

function answer(msg: Exclude<MainToPlay, { type: 'play/init' }>): void {
  switch (msg.type) {
    case 'play/describe':
      post({ type: 'play/described', id: msg.id, description: parseShareDescription(describeShareLink(msg.payload)) });
      return;
    case 'play/open': {
      const evaluatorEdited = parseShareDescription(describeShareLink(msg.payload)).evaluatorEdited;
      const view = open(() => new SharedCreature(msg.payload, msg.taskJson, msg.creatureJson), evaluatorEdited);
      post({ type: 'play/opened', id: msg.id, view }, [view.replay.poses.buffer]);
      return;
    }
    case 'play/open-run': {
      const view = open(() => SharedCreature.fromRunFile(msg.text), false);
      post({ type: 'play/opened', id: msg.id, view }, [view.replay.poses.buffer]);
      return;
    }
    case 'play/open-genome': {
      const view = open(
        () => SharedCreature.fromGenome(msg.genomeJson, msg.taskJson, msg.creatureJson, msg.seed),
        false,
      );
      post({ type: 'play/opened', id: msg.id, view }, [view.replay.poses.buffer]);
      return;
    }
    case 'play/genome':
      if (!shared) throw new Error('no link is open');
      post({ type: 'play/genome', id: msg.id, json: shared.championJson() });
      return;
    case 'play/export': {
      if (!shared) throw new Error('no link is open');
      const { mm, deg } = EXPORT_TOLERANCE;
      const clip = msg.clip ? JSON.stringify(msg.clip) : undefined;
      const bytes = msg.model
        ? shared.exportRigAnimation(new Uint8Array(msg.model), msg.fps, mm, deg, clip)
        : shared.exportAnimation(msg.fps, mm, deg, clip);
      post({ type: 'play/export', id: msg.id, bytes, note: exportNoteOf(shared.exportReport()) }, [bytes.buffer]);
      return;
    }
  }
}

const DURING: Record<Exclude<MainToPlay, { type: 'play/init' }>['type'], string> = {
  'play/describe': 'reading the link',
  'play/open': 'opening the link',
  'play/genome': 'writing the genome file',
  'play/export': 'exporting the animation',
  'play/open-run': 'opening the run file',
  'play/open-genome': 'opening the genome file',
};

self.onmessage = async (event: MessageEvent<unknown>) => {
  const msg = event.data;
  if (!isMainToPlay(msg)) return;
  if (msg.type === 'play/init') {
    ready ??= instantiate(msg.module);
    return;
  }
  if (poisoned || !ready) {
    post({
      type: 'play/failed',
      id: msg.id,
      during: DURING[msg.type],
      message: poisoned ? 'the worker stopped after an earlier failure' : 'the worker was not started',
      fatal: true,
    });
    return;
  }
  try {
    await ready;
    answer(msg);
  } catch (err) {
    const d = describeFailure(err);
    if (d.fatal) poisoned = true;
    post({ type: 'play/failed', id: msg.id, during: DURING[msg.type], message: d.message, fatal: d.fatal });
  }
};
