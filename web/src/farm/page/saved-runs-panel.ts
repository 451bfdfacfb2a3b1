/**
 * The farm's "Saved runs" card (issue 9 §3): after every generation each
 * environment's checkpoint is saved with its settings and history
 * (`farm/saved-runs.ts`), so a reload or a crash loses at most one
 * generation; the card lists the runs saved by earlier visits, each with
 * *Resume run (task, generation N)* and *Delete*. Its status line says what
 * was saved last, or that saving failed (storage full, private mode) while
 * evolution goes on.
 */
import { h, setChildren } from '../../ui/dom';
import type { EnvController } from '../env-controller';
import { describeStorageError, SAVED_RUN_VERSION, SavedRuns, type SavedRun, type SavedRunSummary } from '../saved-runs';
import { setText, type FarmContext } from './context';

export interface SavedRunsPanel {
  element: HTMLElement;
  dispose(): void;
}

function savedWhen(ms: number): string {
  return new Date(ms).toLocaleString(undefined, { dateStyle: 'short', timeStyle: 'short' });
}

export function savedRunsPanel(ctx: FarmContext): SavedRunsPanel {
  const list = h('ul', { class: 'saved-runs', testid: 'farm-saved-runs' });
  const note = h('p', { class: 'take-home-note', testid: 'farm-saved-note', attrs: { 'aria-live': 'polite' } });
  const element = h(
    'div',
    { class: 'take-home', testid: 'farm-saved-card' },
    h('h3', { class: 'panel-title' }, 'Saved runs'),
    list,
    note,
  );
  let store: SavedRuns | null = null;
  /** Why nothing can be saved ('' while storage works). */
  let unavailable = '';
  /** Runs saved at least once by this page (the list is refreshed after a run's first save: it may drop an old one). */
  const savedHere = new Set<string>();

  const say = (text: string, state: 'ok' | 'error'): void => {
    setText(note, text);
    note.dataset.state = state;
  };

  function row(run: SavedRunSummary): HTMLElement {
    const resume = h(
      'button',
      { class: 'btn btn-small', testid: 'farm-resume-run', attrs: { type: 'button' } },
      `Resume run (${run.task}, generation ${run.generation})`,
    );
    const remove = h(
      'button',
      {
        class: 'btn btn-small',
        testid: 'farm-delete-run',
        attrs: { type: 'button', 'aria-label': `Delete the saved ${run.task} run` },
      },
      'Delete',
    );
    resume.addEventListener('click', () => void open(run.id));
    remove.addEventListener('click', () => void drop(run.id));
    return h(
      'li',
      { attrs: { 'data-run': run.id } },
      resume,
      ' ',
      remove,
      h('span', { class: 'caption' }, ` seed ${run.seed}, saved ${savedWhen(run.savedAt)}`),
    );
  }

  async function refresh(): Promise<void> {
    if (!store) return;
    try {
      const live = new Set(ctx.envs.map((e) => e.snapshot.runId));
      const runs = (await store.list()).filter((r) => !live.has(r.id));
      if (ctx.disposed) return;
      setChildren(list, ...runs.map(row));
      element.dataset.count = String(runs.length);
    } catch (err) {
      say(`Could not read the saved runs: ${describeStorageError(err)}.`, 'error');
    }
  }

  async function open(id: string): Promise<void> {
    if (!store) return;
    let run: SavedRun | null;
    try {
      run = await store.get(id);
    } catch (err) {
      say(`Could not read that saved run: ${describeStorageError(err)}.`, 'error');
      return;
    }
    if (!run) {
      say(
        `That saved run is gone or was saved by another version of the page (not version ${SAVED_RUN_VERSION}).`,
        'error',
      );
    } else {
      await ctx.actions.resumeRun(run);
      say(`Resumed the ${run.task} run at generation ${run.generation}.`, 'ok');
    }
    await refresh();
  }

  async function drop(id: string): Promise<void> {
    if (!store) return;
    try {
      await store.remove(id);
    } catch (err) {
      say(`Could not delete that saved run: ${describeStorageError(err)}.`, 'error');
    }
    await refresh();
  }

  async function save(env: EnvController): Promise<void> {
    const cp = env.snapshot.checkpoint;
    if (!cp) return;
    if (!store) {
      say(
        unavailable ? `Runs are not saved: ${unavailable}. Evolution goes on.` : 'Opening the saved runs…',
        unavailable ? 'error' : 'ok',
      );
      return;
    }
    if (cp.error) {
      say(`Generation ${cp.generation} was not saved: ${cp.error}. Evolution goes on.`, 'error');
      return;
    }
    const s = env.settings;
    const texts = env.engineTexts;
    const run: SavedRun = {
      version: SAVED_RUN_VERSION,
      id: env.snapshot.runId,
      savedAt: Date.now(),
      task: s.files.id,
      taskJson: texts.taskJson,
      creatureJson: texts.creatureJson,
      seed: s.seed,
      overrides: { ...s.task },
      neat: { ...s.neat },
      evaluator: s.evaluator,
      mode: s.mode,
      generation: cp.generation,
      checkpoint: cp.bytes,
      history: env.model.history(),
    };
    try {
      await store.put(run);
    } catch (err) {
      say(`Generation ${cp.generation} was not saved: ${describeStorageError(err)}. Evolution goes on.`, 'error');
      return;
    }
    if (ctx.disposed) return;
    say(`Saved ${run.task} at generation ${run.generation}: a reload resumes from here.`, 'ok');
    note.dataset.run = run.id;
    note.dataset.generation = String(run.generation);
    if (!savedHere.has(run.id)) {
      savedHere.add(run.id);
      await refresh();
    }
  }

  ctx.signals.checkpoint.add((env) => void save(env));
  void SavedRuns.open().then(
    (s) => {
      if (ctx.disposed) {
        s.close();
        return;
      }
      store = s;
      void refresh();
    },
    (err: unknown) => {
      unavailable = describeStorageError(err);
      say(`Runs are not saved: ${unavailable}. Evolution goes on.`, 'error');
    },
  );

  return {
    element,
    dispose() {
      store?.close();
      store = null;
    },
  };
}
