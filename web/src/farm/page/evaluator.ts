/**
 * The evaluator card: the editor (checked as the user types by the lint
 * worker, with the task's names for completion), its status line, and "Task’s
 * evaluator". A valid text goes to the selected environment, which answers
 * from which generation it applies. Draws 'evaluator'.
 */
import { formatDiagnostic } from '../../ui/diagnostics';
import { h } from '../../ui/dom';
import { EvaluatorEditor } from '../../ui/evaluator-editor';
import type { EnvController } from '../env-controller';
import type { FarmContext } from './context';

export interface EvaluatorPanel {
  element: HTMLElement;
  destroy(): void;
}

export function evaluatorPanel(ctx: FarmContext): EvaluatorPanel {
  const editorHost = h('div', { class: 'editor-host' });
  const evalStatus = h('p', { class: 'evaluator-status', testid: 'evaluator-status' });
  const restoreEvalBtn = h(
    'button',
    { class: 'btn btn-small', testid: 'evaluator-restore', attrs: { type: 'button' } },
    'Task’s evaluator',
  );
  const element = h(
    'div',
    { class: 'card farm-editor' },
    h(
      'div',
      { class: 'chart-head' },
      h('h2', {}, 'Evaluator'),
      h('span', { class: 'legend-inline' }, 'scores each creature every frame; checked as you type'),
      restoreEvalBtn,
    ),
    editorHost,
    evalStatus,
  );
  let editor: EvaluatorEditor | null = null;

  ctx.draw.register('evaluator', () => {
    const env = ctx.selected;
    if (!env) return;
    const m = env.model;
    evalStatus.classList.remove('bad', 'good', 'pending');
    if (m.evaluatorProblems.length > 0) {
      const first = m.evaluatorProblems[0];
      evalStatus.classList.add('bad');
      evalStatus.textContent = `Not applied — ${m.evaluatorProblems.length} problem${m.evaluatorProblems.length === 1 ? '' : 's'}, first at ${first ? formatDiagnostic(first) : ''}. The last valid evaluator stays in force; evolution continues.`;
    } else if (m.evaluatorPending) {
      evalStatus.classList.add('pending');
      evalStatus.textContent = 'Checking…';
    } else {
      evalStatus.classList.add('good');
      evalStatus.textContent =
        m.evaluatorFrom > 0
          ? `Valid. In force from generation ${m.evaluatorFrom}.`
          : m.generationsDone > 0
            ? 'Valid. In force since generation 0.'
            : 'Valid. Applies from generation 0.';
    }
  });

  async function loadNames(env: EnvController): Promise<void> {
    const lint = ctx.lint;
    if (!lint || !editor) return;
    try {
      const names = await lint.names(env.taskJson, env.settings.files.creatureJson);
      if (ctx.selected === env) editor.setNames(names);
    } catch {
      // Completion without the task's names still offers functions and keywords.
    }
  }

  ctx.signals.started.add(({ evaluator }) => {
    const lint = ctx.lint;
    editor = new EvaluatorEditor(editorHost, {
      initial: evaluator,
      check: (source) => {
        const env = ctx.selected;
        if (!env || !ctx.lint) return Promise.resolve([]);
        return ctx.lint.check(source, env.taskJson, env.settings.files.creatureJson);
      },
      onEdit: (source) => {
        ctx.selected?.editDraft(source);
        ctx.draw.drawNow('evaluator');
      },
      onChecked: ({ source, diagnostics }) => {
        const env = ctx.selected;
        if (!env || source !== editor?.text) return;
        env.noteDraft(source, diagnostics);
        if (diagnostics.length === 0 && source !== env.model.evaluatorInForce) env.applyEvaluator(source);
        ctx.draw.drawNow('evaluator');
      },
    });
    void lint?.functions.then((fns) => editor?.setFunctions(fns));
  });
  ctx.signals.selectedEvent.add((what) => {
    if (what === 'ready' || what === 'generation' || what === 'evaluator') ctx.draw.invalidate('evaluator');
  });
  ctx.signals.selection.add((why) => {
    const env = ctx.selected;
    if (!env || why === 'reset') return;
    editor?.setText(why === 'select' ? env.model.evaluatorDraft : env.settings.evaluator);
    void loadNames(env);
  });
  restoreEvalBtn.addEventListener('click', () => {
    if (ctx.selected) editor?.setText(ctx.selected.settings.files.defaults.evaluator);
  });

  return {
    element,
    destroy() {
      editor?.destroy();
    },
  };
}
