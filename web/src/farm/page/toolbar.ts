/**
 * The farm's controls (the side card's top): task (grouped: paper, challenge,
 * demo), Start/Step/Reset, speed,
 * "follow the champion" and "3D view", the status pill with the solved note,
 * and the generation's progress. Draws the 'head' (task blurb), 'controls'
 * and 'progress' views and the solved note of 'stats'.
 */
import { button, h } from '../../ui/dom';
import type { EnvStatus } from '../env-model';
import { isCreatureTaskId, TASK_GROUP_TITLES, TASKS, type TaskGroup } from '../../creature/tasks';
import { setText, type FarmContext } from './context';

const STATUS_TEXT: Record<EnvStatus, string> = {
  loading: 'Starting…',
  ready: 'Ready',
  running: 'Evolving',
  pausing: 'Pausing…',
  paused: 'Paused',
  failed: 'Stopped by an error',
};

/** What the 3D view panel does for the toolbar's check boxes. */
export interface ViewSwitches {
  setFollow(on: boolean): void;
  setEnabled(on: boolean): void;
  setSkinShown(on: boolean): void;
}

export interface Toolbar {
  element: HTMLElement;
  /** Flips "Follow the champion" as a click would (the F shortcut). */
  toggleFollow(): void;
}

export function toolbarPanel(ctx: FarmContext, view: ViewSwitches): Toolbar {
  const { actions, draw } = ctx;
  const taskSelect = h('select', { testid: 'farm-task', attrs: { 'aria-label': 'Task' } });
  // One <optgroup> per group (paper, challenge, demo), in the list's order.
  const groups = new Map<TaskGroup, HTMLElement>();
  for (const t of TASKS) {
    let group = groups.get(t.group);
    if (!group) {
      group = h('optgroup', { attrs: { label: TASK_GROUP_TITLES[t.group] } });
      groups.set(t.group, group);
      taskSelect.append(group);
    }
    group.append(h('option', { attrs: { value: t.id, title: t.blurb } }, t.title));
  }
  // A task that is not built in (an imported creature's template) gets its
  // own option here while it runs, so the picker never shows a blank.
  const importedGroup = h('optgroup', { testid: 'farm-task-imported', attrs: { label: 'Your creature' } });
  const showTask = (id: string): void => {
    if (TASKS.some((t) => t.id === id)) importedGroup.remove();
    else {
      importedGroup.replaceChildren(
        h('option', { attrs: { value: id, title: 'The task the import panel started' } }, id),
      );
      if (!importedGroup.isConnected) taskSelect.append(importedGroup);
    }
    taskSelect.value = id;
  };
  const taskBlurb = h('p', { class: 'task-blurb', testid: 'farm-task-blurb' });
  const startBtn = button({ class: 'btn btn-primary', testid: 'farm-start', title: 'Start or pause (Space)' }, 'Start');
  const stepBtn = button(
    { class: 'btn', testid: 'farm-step', title: 'Run one generation as fast as possible, then pause (N)' },
    'Step',
  );
  const resetBtn = button(
    { class: 'btn', testid: 'farm-reset', title: 'A new population from the seed, with the run parameters' },
    'Reset',
  );
  const watchBtn = h(
    'button',
    {
      class: 'seg',
      testid: 'farm-speed-watch',
      attrs: { type: 'button', 'aria-pressed': 'false', title: 'Every creature simulated at real time and drawn (T)' },
    },
    'Watch',
  );
  const turboBtn = h(
    'button',
    {
      class: 'seg',
      testid: 'farm-speed-turbo',
      attrs: {
        type: 'button',
        'aria-pressed': 'false',
        title: 'As fast as the cores allow; the last champion replays (T)',
      },
    },
    'Turbo',
  );
  const followBox = h('input', { testid: 'farm-follow', attrs: { type: 'checkbox' } });
  const viewBox = h('input', { testid: 'farm-view-on', attrs: { type: 'checkbox' } });
  viewBox.checked = ctx.url.view;
  const skinBox = h('input', { testid: 'farm-skin', attrs: { type: 'checkbox' } });
  skinBox.checked = ctx.url.skin;
  const progressFill = h('div', { class: 'progress-fill' });
  const progressBar = h(
    'div',
    {
      class: 'progress',
      testid: 'farm-progress',
      attrs: { role: 'progressbar', 'aria-valuemin': '0', 'aria-valuemax': '100', 'aria-valuenow': '0' },
    },
    progressFill,
  );
  const progressText = h('span', { class: 'progress-text', testid: 'farm-progress-text' });
  const statePill = h('span', { class: 'pill', testid: 'farm-status' }, 'Loading…');
  const solvedNote = h('span', { class: 'solved-note', testid: 'farm-solved', hidden: true });

  const element = h(
    'div',
    {},
    h('label', { class: 'field' }, h('span', { class: 'field-label' }, 'Task'), taskSelect),
    taskBlurb,
    h('div', { class: 'button-row' }, startBtn, stepBtn, resetBtn),
    h(
      'div',
      { class: 'seg-row' },
      h('span', { class: 'field-label' }, 'Speed'),
      h('div', { class: 'segmented', attrs: { role: 'group', 'aria-label': 'Speed' } }, watchBtn, turboBtn),
    ),
    h(
      'div',
      { class: 'check-row' },
      h('label', { class: 'check' }, followBox, 'Follow the champion'),
      h(
        'label',
        { class: 'check', title: 'Switch drawing off to give every core to evolution (slow machines)' },
        viewBox,
        '3D view',
      ),
      h(
        'label',
        {
          class: 'check',
          title:
            'Imported creatures: draw the original model, its skeleton following the bodies (off: the bodies as shapes; URL option skin=off)',
        },
        skinBox,
        'Model mesh',
      ),
    ),
    h('div', { class: 'status-row' }, statePill, solvedNote),
    progressBar,
    progressText,
  );

  draw.register('head', () => {
    const env = ctx.selected;
    if (!env) return;
    showTask(env.settings.files.id);
    const entry = TASKS.find((t) => t.id === env.settings.files.id);
    taskBlurb.textContent = `${entry?.blurb ?? ''} ${env.settings.files.defaults.description}`;
  });
  draw.register('controls', () => {
    const m = ctx.selected?.model;
    const status = m?.status ?? 'loading';
    setText(statePill, STATUS_TEXT[status]);
    statePill.dataset.state = status;
    setText(
      startBtn,
      status === 'running' ? 'Pause' : status === 'paused' || status === 'pausing' ? 'Resume' : 'Start',
    );
    startBtn.disabled = status === 'loading' || status === 'failed';
    stepBtn.disabled = status === 'loading' || status === 'failed' || status === 'running' || status === 'pausing';
    resetBtn.disabled = !ctx.selected;
    const mode = m?.mode ?? 'watch';
    watchBtn.setAttribute('aria-pressed', String(mode === 'watch'));
    turboBtn.setAttribute('aria-pressed', String(mode === 'turbo'));
  });
  draw.register('progress', () => {
    const m = ctx.selected?.model;
    const p = m ? m.progress : 0;
    progressFill.style.transform = `scaleX(${Math.max(0, Math.min(1, p)).toFixed(3)})`;
    progressBar.setAttribute('aria-valuenow', String(Math.round(p * 100)));
    if (!m || m.status === 'loading') setText(progressText, '');
    else
      setText(
        progressText,
        `Generation ${m.generation}: ${m.progressPhase === 'watch' ? 'episode' : 'evaluated'} ${Math.round(p * 100)} %`,
      );
  });
  draw.register('stats', () => {
    const m = ctx.selected?.model;
    if (m && m.solvedAt !== null) {
      solvedNote.hidden = false;
      setText(solvedNote, `Solved at generation ${m.solvedAt}`);
    } else solvedNote.hidden = true;
  });

  ctx.signals.selectedEvent.add((what) => {
    if (what === 'ready') draw.invalidate('head', 'controls', 'progress');
    else if (what === 'status' || what === 'error') draw.invalidate('controls');
    else if (what === 'progress') draw.invalidate('progress');
  });
  ctx.signals.selection.add(() => {
    if (ctx.selected) showTask(ctx.selected.settings.files.id);
  });

  startBtn.addEventListener('click', () => actions.toggleRun());
  stepBtn.addEventListener('click', () => ctx.selected?.step());
  resetBtn.addEventListener('click', () => actions.reset());
  watchBtn.addEventListener('click', () => actions.setMode('watch'));
  turboBtn.addEventListener('click', () => actions.setMode('turbo'));
  followBox.addEventListener('change', () => view.setFollow(followBox.checked));
  viewBox.addEventListener('change', () => view.setEnabled(viewBox.checked));
  skinBox.addEventListener('change', () => view.setSkinShown(skinBox.checked));
  taskSelect.addEventListener('change', () => {
    const id = taskSelect.value;
    if (id === 'xor') {
      location.hash = '#/xor';
      return;
    }
    if (isCreatureTaskId(id)) actions.changeTask(id);
  });
  taskSelect.value = ctx.url.task ?? 'quadbot-stand';

  return {
    element,
    toggleFollow() {
      followBox.checked = !followBox.checked;
      followBox.dispatchEvent(new Event('change'));
    },
  };
}
