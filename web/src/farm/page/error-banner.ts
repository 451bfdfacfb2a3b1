/** The page's error banner (one message at a time, dismissable) and the note listing refused URL options. */
import { h } from '../../ui/dom';

export interface ErrorBanner {
  element: HTMLElement;
  show(title: string, message: string): void;
  hide(): void;
}

export function errorBanner(): ErrorBanner {
  const title = h('strong', {});
  const text = h('pre', { class: 'error-text', testid: 'error-message' });
  const element = h(
    'div',
    { class: 'error-banner', testid: 'error-banner', hidden: true, attrs: { role: 'alert' } },
    h('div', { class: 'error-body' }, title, text),
    h(
      'button',
      { class: 'btn btn-small', attrs: { type: 'button' }, on: { click: () => (element.hidden = true) } },
      'Dismiss',
    ),
  );
  return {
    element,
    show(t, message) {
      title.textContent = t;
      text.textContent = message;
      element.hidden = false;
    },
    hide() {
      element.hidden = true;
    },
  };
}

/** The URL options the page could not use, said once at the top. */
export function urlProblemsNote(problems: readonly string[]): HTMLElement {
  return h(
    'p',
    { class: 'field-error', testid: 'farm-url-problems', hidden: problems.length === 0 },
    problems.join('; '),
  );
}
