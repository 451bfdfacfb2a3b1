/**
 * The shared creature view (`#/play?c=<payload>`, issue 9): opens a share
 * link — or a run or genome file fetched from `#/play?src=<URL>`
 * (size-bounded, `share/fetch-file.ts`) — in its own worker (`workers/play-client.ts`) against this site's
 * copies of the built-in files the link names, replays the champion in the
 * 3D view at once, and shows the task, generation, stored and recomputed
 * fitness with a verdict (identical bits, or a visible mismatch) and a
 * notice when the built-in files changed. *Download* saves the champion as
 * a genome file, *Export animation* its replay as `.glb`, *Evolve from this*
 * opens the farm with a run seeded from it, on the link's task or another
 * task of the same creature (the paper's evolving on top of old behaviour). A link that cannot be opened
 * (bad base64, truncated, wrong version, a genome that does not fit, a
 * decompression bomb…) is said in the page with Rust's message; nothing
 * else is affected.
 *
 * `&t=<seconds>` (with `c=` or `src=`; 0 to 600, `share/share-url.ts`) holds
 * both replays at that episode time instead of playing them: the recorded
 * frame nearest to it (frame i is the state after i physics steps), with the
 * camera framed on the first frame as when it plays and then moved along
 * with the creature (the view follows it, as while playing), and the
 * captions say which frame. A time past the episode's last frame is a problem, not a
 * clamp. `npm run stills` takes its pictures this way.
 */
import type { ExportFps } from '../protocol/env';
import { MAX_MODEL_BYTES } from '../protocol/import';
import type { SharedView } from '../protocol/play';
import { SceneView } from '../scene/scene-view';
import { fetchBounded, srcFileKind } from '../share/fetch-file';
import { championFileStem, championOfGeneration, evolveFromHash, parsePlayHash } from '../share/share-url';
import { verdictOf } from '../share/verdict';
import { clipOptions } from '../ui/clip-options';
import { button, h, setChildren } from '../ui/dom';
import { downloadFile } from '../ui/download';
import type { PageDefinition } from '../ui/page';
import { PlayClient } from '../workers/play-client';
import { compiledModule } from '../workers/wasm-module';
import { parsePartShapes } from '../creature/part-shapes';
import { parseWorldShapes } from '../creature/world-shapes';
import { frameAtSeconds } from '../creature/replay';
import {
  CREATURE_TASK_IDS,
  isCreatureTaskId,
  loadBuiltinFile,
  loadTaskFiles,
  TASKS,
  tasksOfCreature,
} from '../creature/tasks';
import type { KinematicView } from './kinematic-view';
import { playHooks, type PlayProgress, type PlayState } from './play-hooks';

/** One fact of the card: its name, and its value (`valueClass` play-text: words that may wrap; else kept on one line). */
const fact = (name: string, value: HTMLElement, valueClass = ''): HTMLElement =>
  h('div', { class: 'play-fact' }, h('dt', {}, name), h('dd', valueClass ? { class: valueClass } : {}, value));
const message = (err: unknown): string => (err instanceof Error ? err.message : String(err));
/** Seconds as captions show them (ms precision, no trailing zeros). */
const seconds = (s: number): string => String(Number(s.toFixed(3)));
/** The caption's note on a held replay ('' while it plays). */
const heldText = (v: SharedView, held: number | null): string =>
  held === null
    ? ''
    : ` · held at ${seconds(held * v.dtSeconds)} s (frame ${held}, of ${v.replay.frameCount} recorded)`;

function mount(container: HTMLElement): () => void {
  let disposed = false;
  let client: PlayClient | null = null;
  let scene: SceneView | null = null;
  let kinematic: KinematicView | null = null;
  let replay: SharedView['replay'] | null = null;
  const request = parsePlayHash(location.hash);

  const status = h('p', { class: 'play-status', testid: 'play-status' }, 'Opening the link…');
  const problem = h('p', { class: 'play-problem', testid: 'play-problem', hidden: true, attrs: { role: 'alert' } });
  const task = h('span', { testid: 'play-task' }, '–');
  const generation = h('span', { testid: 'play-generation' }, '–');
  const stored = h('span', { testid: 'play-stored' }, '–');
  const recomputed = h('span', { testid: 'play-recomputed' }, '–');
  const verdict = h('p', { class: 'play-verdict', testid: 'play-verdict' });
  const notes = h('div', { class: 'play-warning', testid: 'play-notes' });
  const downloadBtn = button(
    { class: 'btn', testid: 'play-download', title: 'Save the champion as a NEAT genome file' },
    'Download',
  );
  const exportBtn = button(
    { class: 'btn', testid: 'play-export', title: 'Save the replay as a glTF (.glb) animation' },
    'Export animation',
  );
  const rigInput = h('input', {
    testid: 'play-export-rig-input',
    hidden: true,
    attrs: { type: 'file', accept: '.glb,.gltf,model/gltf-binary,model/gltf+json' },
  });
  const rigBtn = h(
    'button',
    {
      class: 'btn',
      testid: 'play-export-rig',
      attrs: {
        type: 'button',
        title:
          'An imported creature: pick the model it was imported from (or a file exported on it, to add this clip to its clips) to get the clip on that model’s own rig',
      },
    },
    'Export on its model…',
  );
  const clip = clipOptions('play-export');
  const fpsSelect = h(
    'select',
    { testid: 'play-export-fps', attrs: { 'aria-label': 'Animation frame rate' } },
    h('option', { attrs: { value: '0' } }, 'physics rate'),
    h('option', { attrs: { value: '30' } }, '30 fps'),
  );
  const evolveLink = h(
    'a',
    {
      class: 'btn btn-primary',
      testid: 'play-evolve',
      hidden: true,
      attrs: { title: 'A new run on the farm whose first population is this champion and mutated copies of it' },
    },
    'Evolve from this',
  );
  // On the link's task or another task of the same creature (e.g. a stand champion goes on to quadbot-wave).
  const evolveTask = h('select', { testid: 'play-evolve-task', attrs: { 'aria-label': 'Task to evolve on' } });
  const evolveTaskField = h(
    'label',
    { class: 'field', hidden: true },
    h('span', { class: 'field-label' }, 'Evolve on task'),
    evolveTask,
  );
  const actionNote = h('p', { class: 'take-home-note', testid: 'play-action-note', attrs: { 'aria-live': 'polite' } });
  const details = h(
    'div',
    { class: 'play-details', hidden: true },
    h(
      'dl',
      { class: 'play-facts' },
      fact('Task', task, 'play-text'),
      fact('Generation', generation),
      fact('Stored fitness', stored),
      fact('Recomputed here', recomputed),
    ),
    verdict,
    notes,
    h('div', { class: 'button-row' }, downloadBtn, exportBtn, rigBtn, rigInput),
    h(
      'label',
      { class: 'field take-home-fps' },
      h('span', { class: 'field-label' }, 'Animation frame rate'),
      fpsSelect,
    ),
    clip.element,
    evolveTaskField,
    h('div', { class: 'button-row' }, evolveLink),
    actionNote,
  );
  const sceneHost = h('div', { class: 'scene-host', testid: 'scene' });
  const caption = h('div', { class: 'scene-caption', testid: 'scene-caption' });
  const skinNote = h('div', {
    class: 'scene-skin-note',
    testid: 'scene-skin-note',
    hidden: true,
    attrs: { 'data-state': 'fallback' },
  });
  const view = h(
    'div',
    { class: 'card play-view scene-wrap', hidden: true },
    sceneHost,
    h('div', { class: 'scene-notes' }, caption, skinNote),
  );
  const kinematicHost = h('div', { class: 'scene-host', testid: 'kinematic' });
  const kinematicCaption = h(
    'div',
    { class: 'scene-caption', testid: 'kinematic-caption' },
    'Kinematic replay: loading the exported clip…',
  );
  const kinematicCard = h(
    'div',
    { class: 'card play-view scene-wrap', testid: 'kinematic-card', hidden: true },
    kinematicHost,
    h('div', { class: 'scene-notes' }, kinematicCaption),
  );
  setChildren(
    container,
    h(
      'section',
      { class: 'page page-play', testid: 'play-page' },
      h(
        'div',
        { class: 'play-grid' },
        h('aside', { class: 'card' }, h('h2', {}, 'Shared creature'), status, problem, details),
        h('div', { class: 'play-pair' }, view, kinematicCard),
      ),
    ),
  );

  const progress: PlayProgress = {
    state: 'loading',
    physicsFrames: 0,
    shownFrame: -1,
    heldFrame: null,
    dtSeconds: 0,
    kinematicState: 'loading',
  };
  // `window.__play`, in the test build only (production drops the call and the module).
  const removeHooks = __TEST_BUILD__
    ? playHooks(progress, { scene: () => scene, kinematic: () => kinematic, replay: () => replay })
    : null;
  const setState = (s: PlayState): void => {
    progress.state = s;
    container.dataset.playState = s;
  };
  setState('loading');

  function fail(text: string): void {
    if (disposed) return;
    setState('problem');
    status.hidden = true;
    problem.hidden = false;
    problem.textContent = text;
  }

  /**
   * `payload`: the share link's, for *Evolve from this* (null for a fetched
   * file); `embeddedCreature`: the link carries its own creature file (an
   * imported creature), whose model it does not carry; `held`: the frame
   * both replays are held at (null: they play).
   */
  async function show(
    v: SharedView,
    payload: string | null,
    embeddedCreature: boolean,
    held: number | null,
  ): Promise<void> {
    task.textContent = v.taskName;
    generation.textContent = String(v.generation);
    stored.textContent = String(v.storedFitness);
    recomputed.textContent = String(v.recomputedFitness);
    const verdictShown = verdictOf(v);
    verdict.textContent = verdictShown.text;
    verdict.dataset.state = verdictShown.state;
    setChildren(notes, ...verdictShown.notes.map((n) => h('p', { testid: 'play-note' }, n)));
    if (payload !== null && isCreatureTaskId(v.taskName)) {
      const linkPayload = payload;
      const creature = TASKS.find((t) => t.id === v.taskName)?.creature ?? '';
      setChildren(evolveTask, ...tasksOfCreature(creature).map((id) => h('option', { attrs: { value: id } }, id)));
      evolveTask.value = v.taskName;
      const point = (): void => evolveLink.setAttribute('href', evolveFromHash(evolveTask.value, linkPayload));
      evolveTask.addEventListener('change', point);
      point();
      evolveTaskField.hidden = false;
      evolveLink.hidden = false;
    }
    status.textContent =
      payload === null && !v.hasStoredFitness
        ? `Genome file on ${v.taskName}, episode seed ${v.runSeed}.`
        : `The ${championOfGeneration(v.generation)}, run seed ${v.runSeed}.`;
    details.hidden = false;
    view.hidden = false;
    const shapes = parsePartShapes(v.partShapesJson);
    const s = await SceneView.create(sceneHost);
    if (disposed) {
      s.dispose();
      return;
    }
    scene = s;
    s.onError = (m) => (actionNote.textContent = `The 3D view failed: ${m}`);
    // One creature: no farm rows; the camera keeps to it, so a walker does not walk out of the view.
    s.setCreature(shapes, 1, false);
    s.setFollow(true);
    s.setWorld(parseWorldShapes(v.worldShapesJson));
    s.setBudget('turbo');
    replay = v.replay;
    progress.dtSeconds = v.dtSeconds;
    progress.heldFrame = held;
    s.onReplayFrame = (frame) => {
      progress.physicsFrames += 1;
      progress.shownFrame = frame;
    };
    const hold = held === null ? {} : { holdFrame: held };
    s.playReplay({
      poses: v.replay.poses,
      frameCount: v.replay.frameCount,
      partCount: v.replay.partCount,
      dtSeconds: v.dtSeconds,
      species: 0,
      ...hold,
    });
    caption.textContent = `${v.taskName} · ${championOfGeneration(v.generation)} · physics replay (Rapier, recomputed here)${heldText(v, held)}`;
    if (embeddedCreature) {
      // The farm draws an imported creature as its mesh only with the model the user imported there.
      skinNote.hidden = false;
      skinNote.textContent =
        'Drawn as bodies: this link carries the creature file but not the model it was imported from, so the original mesh cannot be shown here.';
    }
    setState('shown');
    void showKinematic(v, held);

    const stem = championFileStem(v.taskName, v.generation);
    downloadBtn.addEventListener('click', () => {
      client?.genomeJson().then(
        (json) => {
          downloadFile(`${stem}.genome.json`, json, 'application/json');
          actionNote.textContent = `Downloaded ${stem}.genome.json.`;
        },
        (err: unknown) => (actionNote.textContent = `Download failed: ${message(err)}`),
      );
    });
    exportBtn.addEventListener('click', () => {
      const fps: ExportFps = fpsSelect.value === '30' ? 30 : 0;
      client?.exportAnimation(fps, undefined, clip.choice()).then(
        ({ bytes, note }) => {
          downloadFile(`${stem}.glb`, bytes, 'model/gltf-binary');
          actionNote.textContent = `Downloaded ${stem}.glb (${bytes.length} bytes): ${note}.`;
        },
        (err: unknown) => (actionNote.textContent = `Export failed: ${message(err)}`),
      );
    });
    rigBtn.addEventListener('click', () => rigInput.click());
    rigInput.addEventListener('change', () => {
      const file = rigInput.files?.[0];
      rigInput.value = '';
      if (!file) return;
      if (file.size > MAX_MODEL_BYTES) {
        actionNote.textContent = `${file.name}: models over 64 MiB are refused`;
        return;
      }
      const fps: ExportFps = fpsSelect.value === '30' ? 30 : 0;
      void file
        .arrayBuffer()
        .then((model) => client?.exportAnimation(fps, model, clip.choice()))
        .then(
          (answer) => {
            if (!answer) return;
            const { bytes, note } = answer;
            downloadFile(`${stem}-rig.glb`, bytes, 'model/gltf-binary');
            actionNote.textContent = `Downloaded ${stem}-rig.glb (${bytes.length} bytes) on the rig of ${file.name}: ${note}.`;
          },
          (err: unknown) => (actionNote.textContent = `Export failed: ${message(err)}`),
        );
    });
  }

  /** The exported clip played without physics beside the physics replay (issue 9 §4). */
  async function showKinematic(v: SharedView, held: number | null): Promise<void> {
    kinematicCard.hidden = false;
    const say = (text: string, state: string): void => {
      kinematicCaption.textContent = text;
      progress.kinematicState = state;
    };
    try {
      const bytes = (await client?.exportAnimation(0))?.bytes;
      if (!bytes) return;
      const { KinematicView } = await import('./kinematic-view');
      if (disposed) return;
      const k = await KinematicView.create(kinematicHost, bytes, v.replay.partCount);
      if (disposed) {
        k.dispose();
        return;
      }
      kinematic = k;
      if (held !== null) k.hold(held * v.dtSeconds);
      const drawn = k.drawing ? '' : ' (not drawn: this browser gives no WebGL here)';
      say(
        `${v.taskName} · kinematic replay: the exported .glb clip (${bytes.length} bytes), keyframes only, no physics${heldText(v, held)}${drawn}`,
        'shown',
      );
    } catch (err) {
      say(`The kinematic replay could not be shown: ${message(err)}`, message(err));
    }
  }

  /** A share link: described, its built-in files fetched, then opened in the worker. */
  async function openLink(c: PlayClient, payload: string): Promise<void> {
    let description;
    try {
      description = await c.describe(payload);
    } catch (err) {
      return fail(`This link cannot be opened: ${message(err)}`);
    }
    let taskJson = '';
    let creatureJson = '';
    try {
      if (description.taskBuiltin) taskJson = await loadBuiltinFile(description.taskBuiltin, 'task');
      if (description.creatureBuiltin) creatureJson = await loadBuiltinFile(description.creatureBuiltin, 'creature');
    } catch (err) {
      return fail(`The link names built-in files this site cannot give: ${message(err)}`);
    }
    if (disposed) return;
    status.textContent = `Replaying generation ${description.generation} and recomputing its fitness…`;
    let opened: SharedView;
    try {
      opened = await c.open(payload, taskJson, creatureJson);
    } catch (err) {
      return fail(`This link cannot be opened: ${message(err)}`);
    }
    if (!disposed)
      await showOrFail(
        opened,
        payload,
        description.creatureBuiltin === null,
        request.kind === 'link' ? request.at : null,
      );
  }

  /** `#/play?src=`: a run file opens its champion; a genome file needs `task=` (and takes `seed=`). */
  async function openFile(c: PlayClient, src: string, task: string, seed: number): Promise<void> {
    status.textContent = `Fetching ${src}…`;
    let text: string;
    let kind;
    try {
      text = await fetchBounded(src);
      kind = srcFileKind(src, text);
    } catch (err) {
      return fail(`Could not open the file: ${message(err)}`);
    }
    if (disposed) return;
    let opened: SharedView;
    if (kind === 'run') {
      status.textContent = 'Replaying the run file’s champion and recomputing its fitness…';
      try {
        opened = await c.openRun(text);
      } catch (err) {
        return fail(`This run file cannot be opened: ${message(err)}`);
      }
    } else {
      if (!task)
        return fail(
          `${src} is a genome file, which does not say its task: add &task=<name> to the link (${CREATURE_TASK_IDS.join(', ')}).`,
        );
      if (!isCreatureTaskId(task))
        return fail(`task=${task} is not a built-in task: use one of ${CREATURE_TASK_IDS.join(', ')}.`);
      status.textContent = `Replaying the genome file on ${task}…`;
      try {
        const files = await loadTaskFiles(task);
        opened = await c.openGenome(text, files.taskJson, files.creatureJson, seed);
      } catch (err) {
        return fail(`This genome file cannot be replayed on ${task}: ${message(err)}`);
      }
    }
    if (!disposed) await showOrFail(opened, null, false, request.kind === 'file' ? request.at : null);
  }

  /** `at`: the `t=` to hold at (null: play); past the episode's end it is a problem. */
  async function showOrFail(
    opened: SharedView,
    payload: string | null,
    embeddedCreature: boolean,
    at: number | null,
  ): Promise<void> {
    let held: number | null = null;
    if (at !== null) {
      held = frameAtSeconds(at, opened.replay.frameCount, opened.dtSeconds);
      if (held === null) {
        const last = Math.max(0, opened.replay.frameCount - 1);
        return fail(
          `t=${at} is past the end of this episode: its last frame is at ${seconds(last * opened.dtSeconds)} s (frame ${last}; ${opened.dtSeconds.toPrecision(4)} s a frame).`,
        );
      }
    }
    try {
      await show(opened, payload, embeddedCreature, held);
    } catch (err) {
      fail(`The shared creature cannot be shown: ${message(err)}`);
    }
  }

  void (async () => {
    if (request.kind === 'problem') return fail(request.message);
    let module: WebAssembly.Module;
    try {
      module = await compiledModule();
    } catch (err) {
      return fail(`Could not load the WebAssembly module: ${message(err)}`);
    }
    if (disposed) return;
    client = new PlayClient(module);
    if (request.kind === 'file') await openFile(client, request.src, request.task, request.seed);
    else await openLink(client, request.payload);
  })();

  return () => {
    disposed = true;
    client?.terminate();
    scene?.dispose();
    kinematic?.dispose();
    removeHooks?.();
    delete container.dataset.playState;
  };
}

/** The page's entry in the app's page list (reached by links; not in the navigation). */
export const playPage: PageDefinition = {
  path: 'play',
  title: 'Shared creature',
  inNav: false,
  mount,
};
