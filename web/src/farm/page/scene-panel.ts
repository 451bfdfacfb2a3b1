/**
 * The 3D view of the selected environment (its own render worker, see
 * `scene/`): chooses what it shows (the generation at rest before Start, the
 * farm live in watch mode, the last champion's replay in turbo), with the
 * caption saying which, the start-up overlay and the "3D view off" note.
 * The overlay stays up after the environment is ready until the view has
 * drawn what it was handed (the creatures at rest), so the caption never
 * describes creatures over an empty sky.
 * An imported creature is drawn as its original model when the page has the
 * model's bytes (imported in this page: `ctx.models`), its skeleton
 * following the bodies; the skin note says so, or why it is drawn as bodies.
 */
import type { SceneStats, SkinProbePart } from '../../protocol/render';
import { EMPTY_SCENE_STATS, SceneView } from '../../scene/scene-view';
import { championOfGeneration } from '../../share/share-url';
import { h } from '../../ui/dom';
import type { EnvController } from '../env-controller';
import { readSkinSource } from '../skin-binding';
import { setText, type FarmContext } from './context';

export interface ScenePanel {
  element: HTMLElement;
  /** Chooses what the view shows for the selected environment. */
  refresh(): void;
  setFollow(on: boolean): void;
  setEnabled(on: boolean): void;
  /** Imported creatures as their model (true) or as bodies (false). */
  setSkinShown(on: boolean): void;
  frameView(): void;
  setOverlayText(text: string): void;
  /** Creates the view's worker; resolves false if the page went away meanwhile. */
  create(): Promise<boolean>;
  readonly info: SceneStats;
  probe(n: number): Promise<Array<[number, number]>>;
  skinProbe(): Promise<SkinProbePart[] | null>;
  dispose(): void;
}

/** How often the skin note re-reads the view's model state while it loads (ms). */
const SKIN_NOTE_MS = 400;
/** How often the start-up overlay asks whether the view has drawn the creatures (ms). */
const DRAWN_POLL_MS = 100;
/** The longest the overlay waits for that (ms): a view that draws nothing must not cover the page for good. */
const DRAWN_WAIT_MS = 20_000;

/** What the view shows now, so the page hands it a replay or a farm once, not on every event. */
interface Shown {
  env: EnvController | null;
  kind: 'none' | 'initial' | 'farm' | 'replay';
  replay: unknown;
  farmGeneration: number;
}

export function scenePanel(ctx: FarmContext, onReplayFrame: (frame: number) => void): ScenePanel {
  const sceneHost = h('div', { class: 'scene-host', testid: 'scene' });
  const overlayText = h('span', {}, 'Compiling WebAssembly…');
  const overlay = h(
    'div',
    { class: 'scene-overlay', testid: 'scene-overlay' },
    h('span', { class: 'spinner', attrs: { 'aria-hidden': 'true' } }),
    overlayText,
  );
  const caption = h('div', { class: 'scene-caption', testid: 'scene-caption' });
  const hint = h('div', { class: 'scene-hint' }, 'drag to orbit · wheel to zoom · right-drag to pan');
  const viewOff = h(
    'div',
    { class: 'scene-off', testid: 'scene-off', hidden: true },
    '3D view off — every core evolves. Tick “3D view” to draw again.',
  );
  const skinNote = h('div', { class: 'scene-skin-note', testid: 'scene-skin-note', hidden: true });
  const element = h(
    'div',
    { class: 'scene-wrap' },
    sceneHost,
    overlay,
    h('div', { class: 'scene-notes' }, caption, skinNote),
    hint,
    viewOff,
  );
  let scene: SceneView | null = null;
  let follow = false;
  let enabled = ctx.url.view;
  let skinShown = ctx.url.skin;
  /** The selected environment's model, as far as the page knows: what the note says until the view reports. */
  let skinModel: { file: string; why: string } | null = null;
  let shown: Shown = { env: null, kind: 'none', replay: null, farmGeneration: -1 };

  let drawnTimer: ReturnType<typeof setInterval> | null = null;
  const stopWaiting = (): void => {
    if (drawnTimer !== null) clearInterval(drawnTimer);
    drawnTimer = null;
  };
  /** Hides the start-up overlay once the view has drawn the latest poses it was given (or draws nothing). */
  function hideOverlayWhenDrawn(): void {
    stopWaiting();
    const since = performance.now();
    const check = (): void => {
      const info = scene?.info;
      const drawn =
        info !== undefined &&
        info.content !== 'empty' &&
        info.creatures > 0 &&
        info.poseUpdates > 0 &&
        info.drawnPoseUpdates === info.poseUpdates;
      if (!enabled || !scene || drawn || performance.now() - since > DRAWN_WAIT_MS) {
        overlay.hidden = true;
        stopWaiting();
      }
    };
    const waiting = (): void => overlayText.replaceChildren('Placing the creatures…');
    drawnTimer = setInterval(check, DRAWN_POLL_MS);
    check();
    if (drawnTimer !== null) waiting();
  }

  const forget = (env: EnvController | null): void => {
    shown = { env, kind: 'none', replay: null, farmGeneration: -1 };
  };
  function setCreature(env: EnvController): void {
    if (!scene || !env.snapshot.shapes) return;
    scene.setCreature(
      env.snapshot.shapes,
      Math.max(env.model.info?.populationSize ?? 1, env.settings.task.population),
      env.settings.files.defaults.travels,
    );
    scene.setWorld(env.snapshot.world);
    setSkin(env);
  }

  /** Hands the view `env`'s model if the creature has one and the page holds its bytes. */
  function setSkin(env: EnvController): void {
    skinModel = null;
    let source;
    try {
      source = readSkinSource(env.settings.files.creatureJson);
    } catch (err) {
      skinModel = {
        file: 'its model',
        why: `its bone binding cannot be read (${err instanceof Error ? err.message : String(err)})`,
      };
    }
    const model = source ? ctx.models.get(source.hash) : null;
    if (source && model) {
      scene?.setSkin(model.bytes, source.binding);
      skinModel = { file: source.file, why: '' };
    } else {
      scene?.setSkin(null, null);
      if (source)
        skinModel = {
          file: source.file,
          why: `${source.file} is not loaded in this page; import it under “Bring your own creature” to see its mesh`,
        };
    }
    scene?.setSkinShown(skinShown);
    updateSkinNote();
  }

  /** The note under the caption: drawn as the model, or as bodies and why. */
  function updateSkinNote(): void {
    const info = scene?.info;
    let text = '';
    if (skinModel && skinModel.why) text = `Drawn as bodies: ${skinModel.why}.`;
    else if (skinModel && info) {
      if (!skinShown) text = `Drawn as bodies (“Model mesh” is off); the model is ${skinModel.file}.`;
      else if (info.skin === 'failed') text = `Drawn as bodies: ${info.skinNote}.`;
      else if (info.skin === 'shown') text = `Drawn as ${skinModel.file}, its skeleton following the bodies.`;
      else if (info.skin === 'hidden' && info.skinNote) text = `Drawn as bodies: ${info.skinNote}.`;
      else text = `Loading ${skinModel.file}…`;
    }
    skinNote.hidden = text === '';
    skinNote.dataset.state = !skinModel
      ? 'none'
      : skinModel.why || info?.skin === 'failed'
        ? 'fallback'
        : (info?.skin ?? 'loading');
    setText(skinNote, text);
  }
  const skinTimer = setInterval(() => {
    if (skinModel && !skinModel.why) updateSkinNote();
  }, SKIN_NOTE_MS);
  ctx.models.listen((hash) => {
    const env = ctx.selected;
    if (!env || !env.snapshot.shapes) return;
    try {
      if (readSkinSource(env.settings.files.creatureJson)?.hash !== hash) return;
    } catch {
      return;
    }
    // The model of the creature on view just arrived: draw it now, on the same content.
    setCreature(env);
    forget(env);
    refresh();
  });

  /** Shows `env`'s generation on the farm grid (once per generation). */
  function showFarm(env: EnvController): void {
    if (!scene || env.snapshot.watchCreatures === 0) return;
    const generation = env.model.generation;
    if (shown.env === env && shown.kind === 'farm' && shown.farmGeneration === generation) return;
    scene.showFarm(env.snapshot.watchCreatures, env.snapshot.watchSpecies);
    shown = { env, kind: 'farm', replay: null, farmGeneration: generation };
    setText(
      caption,
      env.model.mode === 'watch'
        ? `Generation ${generation} · ${env.snapshot.watchCreatures} creatures at real time`
        : `Generation ${generation} · finishing at full speed`,
    );
  }

  /**
   * Shows `env`'s generation awaiting evaluation at rest on the farm grid
   * (before Start, after Reset, and in turbo until the first champion's
   * replay arrives). The poses are copied: the controller keeps them for
   * when this environment is selected again.
   */
  function showInitial(env: EnvController): void {
    const initial = env.snapshot.initial;
    if (!scene || !initial || initial.species.length === 0) return;
    if (shown.env !== env || shown.kind !== 'initial' || shown.replay !== initial) {
      scene.showFarm(initial.species.length, initial.species);
      scene.setPoses(initial.poses.slice());
      shown = { env, kind: 'initial', replay: initial, farmGeneration: initial.generation };
    }
    const n = initial.species.length;
    const rest = `Generation ${initial.generation} · ${n} creatures at rest`;
    if (env.model.status !== 'running') setText(caption, `${rest} · press Start`);
    else setText(caption, env.model.mode === 'turbo' ? `${rest} · evaluating; the champion replays here next` : rest);
  }

  function refresh(): void {
    const env = ctx.selected;
    if (!scene || !env || !env.snapshot.shapes) return;
    scene.setBudget(env.model.mode);
    scene.setFollow(follow);
    if (env.model.mode === 'turbo' && env.snapshot.replay) {
      const r = env.snapshot.replay;
      if (shown.env !== env || shown.kind !== 'replay' || shown.replay !== r) {
        scene.playReplay({
          poses: r.poses,
          frameCount: r.frameCount,
          partCount: r.partCount,
          dtSeconds: env.model.info?.dtSeconds ?? 1 / 60,
          species: r.species,
        });
        shown = { env, kind: 'replay', replay: r, farmGeneration: -1 };
      }
      setText(caption, `Replay of the ${championOfGeneration(r.generation)}`);
    } else if (env.model.mode === 'watch' && env.snapshot.watchCreatures > 0) {
      showFarm(env);
    } else if (env.snapshot.initial && env.model.generationsDone === 0 && env.snapshot.watchCreatures === 0) {
      showInitial(env);
    } else if (shown.kind === 'none') {
      setText(
        caption,
        env.model.mode === 'watch'
          ? 'Watch mode: press Start to see the generation live'
          : 'Turbo: the champion replays here after each generation',
      );
    }
  }

  function setEnabled(on: boolean): void {
    enabled = on;
    scene?.setEnabled(on);
    viewOff.hidden = on;
  }

  ctx.signals.selectedEvent.add((what) => {
    const env = ctx.selected;
    if (!env) return;
    switch (what) {
      case 'ready':
        forget(env);
        setCreature(env);
        refresh();
        hideOverlayWhenDrawn();
        break;
      case 'status':
      case 'initial':
      case 'replay':
        refresh();
        break;
      case 'watch-begin':
        if (env.model.mode === 'watch') showFarm(env);
        break;
      case 'poses':
        const { poses, replay } = env.snapshot;
        if (scene && poses && poses.length > 0 && (env.model.mode === 'watch' || !replay)) {
          showFarm(env);
          // The buffer moves on to the 3D view's worker.
          env.takePoses();
          scene.setPoses(poses);
        }
        break;
      case 'error':
        stopWaiting();
        overlay.hidden = true;
        break;
      default:
        break;
    }
  });
  ctx.signals.selection.add((why) => {
    const env = ctx.selected;
    if (why !== 'task') forget(env);
    if (why === 'select' && env) setCreature(env);
    refresh();
  });

  return {
    element,
    refresh,
    setFollow(on) {
      follow = on;
      scene?.setFollow(on);
    },
    setEnabled,
    setSkinShown(on) {
      skinShown = on;
      scene?.setSkinShown(on);
      updateSkinNote();
    },
    frameView() {
      scene?.frameView();
    },
    setOverlayText(text) {
      overlayText.textContent = text;
    },
    async create() {
      const view = await SceneView.create(sceneHost);
      if (ctx.disposed) {
        view.dispose();
        return false;
      }
      scene = view;
      scene.onReplayFrame = onReplayFrame;
      scene.onError = (message) => {
        stopWaiting();
        overlay.hidden = true;
        ctx.actions.showError('The 3D view failed', message);
      };
      setEnabled(enabled);
      return true;
    },
    get info() {
      return scene ? scene.info : EMPTY_SCENE_STATS;
    },
    probe(n) {
      return scene ? scene.probe(n) : Promise.resolve([]);
    },
    skinProbe() {
      return scene ? scene.skinProbe() : Promise.resolve(null);
    },
    dispose() {
      clearInterval(skinTimer);
      stopWaiting();
      scene?.dispose();
    },
  };
}
