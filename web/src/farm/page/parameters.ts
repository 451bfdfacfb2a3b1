/**
 * The parameters panel (lil-gui): the run's seed, population, episode length
 * and helper workers (applied on Reset), the NEAT values by group (sent to the
 * environment after a short debounce, applied from the next generation), and
 * "Restore defaults"; below it the note saying what applies when. Rebuilt for
 * each selection. Draws 'params'.
 */
import GUI from 'lil-gui';
import { h } from '../../ui/dom';
import type { EnvController } from '../env-controller';
import { clampNeatValue, NEAT_PARAMS } from '../neat-params';
import { EPISODE_SECONDS_RANGE, POPULATION_RANGE } from '../../creature/task-file';
import type { FarmContext } from './context';

/** Debounce of NEAT slider changes before they are sent (ms). */
const NEAT_APPLY_DELAY_MS = 300;

export interface ParametersPanel {
  element: HTMLElement;
  destroy(): void;
}

export function parametersPanel(ctx: FarmContext): ParametersPanel {
  const paramsHost = h('div', { class: 'params', testid: 'farm-params' });
  const paramsNote = h('p', { class: 'params-note', testid: 'farm-params-note' });
  let gui: GUI | null = null;
  let neatTimer: ReturnType<typeof setTimeout> | null = null;

  ctx.draw.register('params', () => {
    const env = ctx.selected;
    if (!env) return;
    const parts: string[] = [];
    const s = env.settings;
    const started = env.model.setup;
    if (
      s.seed !== started.seed ||
      s.task.population !== started.population ||
      s.task.episodeSeconds !== started.episodeSeconds ||
      s.helpers !== started.helpers
    ) {
      parts.push('Run parameters changed: Reset to apply them.');
    }
    if (env.snapshot.neatStatus) {
      parts.push(
        env.snapshot.neatStatus.error
          ? `NEAT parameters refused: ${env.snapshot.neatStatus.error}`
          : `NEAT parameters apply from generation ${env.snapshot.neatStatus.fromGeneration}.`,
      );
    }
    paramsNote.textContent = parts.join(' ');
    paramsNote.classList.toggle('bad', Boolean(env.snapshot.neatStatus?.error));
  });

  function scheduleNeat(env: EnvController, values: Record<string, number>): void {
    if (neatTimer !== null) clearTimeout(neatTimer);
    neatTimer = setTimeout(() => {
      neatTimer = null;
      const clean: Record<string, number> = {};
      for (const p of NEAT_PARAMS) {
        const r = clampNeatValue(p.key, values[p.key]);
        clean[p.key] = r.ok ? r.value : (env.settings.neat[p.key] as number);
      }
      env.applyNeat(clean);
    }, NEAT_APPLY_DELAY_MS);
  }

  function buildGui(): void {
    gui?.destroy();
    const env = ctx.selected;
    if (!env) return;
    gui = new GUI({ container: paramsHost, title: 'Parameters', width: 268 });
    gui.domElement.dataset.testid = 'farm-gui';
    const run = gui.addFolder('Run (applied on Reset)');
    const runValues = {
      seed: env.settings.seed,
      population: env.settings.task.population,
      episode: env.settings.task.episodeSeconds,
      helpers: env.settings.helpers,
    };
    const after = (): void => ctx.draw.drawNow('params');
    run
      .add(runValues, 'seed')
      .step(1)
      .name('seed')
      .onFinishChange((v: number) => {
        env.setSeed(v);
        after();
      });
    run
      .add(runValues, 'population', POPULATION_RANGE.min, 500, 1)
      .name('population')
      .onFinishChange((v: number) => {
        env.setTaskOverrides({ ...env.settings.task, population: Number(v) });
        after();
      });
    run
      .add(runValues, 'episode', EPISODE_SECONDS_RANGE.min, 60, 0.5)
      .name('episode (s)')
      .onFinishChange((v: number) => {
        env.setTaskOverrides({ ...env.settings.task, episodeSeconds: Number(v) });
        after();
      });
    run
      .add(runValues, 'helpers', 0, Math.max(ctx.cores, 4), 1)
      .name('helper workers')
      .onFinishChange((v: number) => {
        env.setHelpers(v);
        after();
      });
    run.close();
    const values = { ...env.settings.neat };
    const folders = new Map<string, GUI>();
    for (const p of NEAT_PARAMS) {
      let folder = folders.get(p.group);
      if (!folder) {
        folder = gui.addFolder(`NEAT · ${p.group}`);
        folder.close();
        folders.set(p.group, folder);
      }
      const c = folder
        .add(values, p.key, p.min, p.max, p.step)
        .name(p.label)
        .onFinishChange(() => scheduleNeat(env, values));
      c.domElement.title = `${p.key}: ${p.help}`;
    }
    gui
      .add(
        {
          restore: () => {
            const d = env.neatDefaults();
            Object.assign(values, d);
            const f = env.settings.files.defaults;
            Object.assign(runValues, { population: f.population, episode: f.episodeSeconds });
            env.setTaskOverrides({ population: f.population, episodeSeconds: f.episodeSeconds });
            gui?.controllersRecursive().forEach((c) => c.updateDisplay());
            scheduleNeat(env, values);
            after();
          },
        },
        'restore',
      )
      .name('Restore defaults');
  }

  ctx.signals.selectedEvent.add((what) => {
    // An opened run file's own population, episode and NEAT values replace the defaults shown so far.
    if (what === 'opened') buildGui();
    else if (what === 'ready' || what === 'generation' || what === 'neat') ctx.draw.invalidate('params');
  });
  ctx.signals.selection.add(() => buildGui());

  return {
    element: h('div', {}, paramsHost, paramsNote),
    destroy() {
      if (neatTimer !== null) clearTimeout(neatTimer);
      gui?.destroy();
    },
  };
}
