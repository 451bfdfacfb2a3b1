/**
 * The environment tabs above the 3D view (one per environment: status dot,
 * task, seed, generation, close button) and "+ Environment". Draws 'tabs':
 * rebuilt when environments come, go or the selection moves; otherwise only
 * their texts change.
 */
import { button, h, setChildren } from '../../ui/dom';
import type { EnvController } from '../env-controller';
import { setText, type FarmContext } from './context';

/** Most environments side by side (each is a worker plus its helpers). */
export const MAX_ENVS = 6;

export function envTabsPanel(ctx: FarmContext): HTMLElement {
  const tabs = h('div', { class: 'env-tabs', testid: 'env-tabs', attrs: { role: 'tablist' } });
  const addEnvBtn = button(
    { class: 'env-add', testid: 'env-add', title: 'Another environment side by side: same task, next seed' },
    '+ Environment',
  );
  addEnvBtn.addEventListener('click', () => ctx.actions.addEnv());
  /** The tabs' elements by environment, and which layout (environments, selection) they were built for. */
  let parts = new Map<EnvController, { dot: HTMLElement; tab: HTMLElement; label: Text; gen: HTMLElement }>();
  let layout = '';

  ctx.draw.register('tabs', () => {
    const { envs, selected } = ctx;
    const now = `${envs.map((e) => e.id).join(',')}|${selected?.id ?? 0}`;
    if (now !== layout) {
      layout = now;
      parts = new Map();
      setChildren(
        tabs,
        ...envs.map((env) => {
          const active = env === selected;
          const dot = h('span', {});
          const label = document.createTextNode('');
          const gen = h('span', { class: 'env-tab-gen', testid: `env-tab-gen-${env.id}` });
          const tab = h(
            'div',
            {
              class: `env-tab${active ? ' active' : ''}`,
              testid: `env-tab-${env.id}`,
              attrs: { role: 'tab', 'aria-selected': String(active) },
            },
            dot,
            h(
              'button',
              { class: 'env-tab-label', attrs: { type: 'button' }, on: { click: () => ctx.actions.selectEnv(env) } },
              label,
              gen,
            ),
            envs.length > 1
              ? h(
                  'button',
                  {
                    class: 'env-close',
                    attrs: {
                      type: 'button',
                      'aria-label': `Close environment ${env.id}`,
                      title: 'Close this environment',
                    },
                    on: { click: () => ctx.actions.removeEnv(env) },
                  },
                  '×',
                )
              : null,
          );
          parts.set(env, { dot, tab, label, gen });
          return tab;
        }),
      );
    }
    for (const [env, p] of parts) {
      const m = env.model;
      if (p.tab.dataset.status !== m.status) p.tab.dataset.status = m.status;
      const dotClass = `dot dot-${m.status}`;
      if (p.dot.className !== dotClass) p.dot.className = dotClass;
      setText(p.label, `${env.id}. ${env.settings.files.id} · seed ${env.settings.seed}`);
      setText(p.gen, `gen ${m.generationsDone > 0 ? m.generation : 0}`);
    }
    addEnvBtn.disabled = envs.length >= MAX_ENVS || !ctx.module;
  });
  return h('div', { class: 'env-bar' }, tabs, addEnvBtn);
}
