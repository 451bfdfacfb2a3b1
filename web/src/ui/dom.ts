/**
 * A tiny element builder, so views read as a tree of `h(tag, props, children)`
 * instead of pages of createElement calls. Text children are set as text
 * (never parsed as HTML), which keeps messages from workers and files inert.
 */

type Child = Node | string | number | null | undefined | false;

/** Attributes and a few properties of a new element. */
export interface Props {
  class?: string;
  id?: string;
  /** Becomes `data-testid`, the hook browser tests use. */
  testid?: string;
  title?: string;
  hidden?: boolean;
  attrs?: Record<string, string>;
  on?: Partial<{ [K in keyof HTMLElementEventMap]: (ev: HTMLElementEventMap[K]) => void }>;
}

/** Creates an element with props and children. */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: Props = {},
  ...children: Child[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  if (props.class) el.className = props.class;
  if (props.id) el.id = props.id;
  if (props.testid) el.dataset.testid = props.testid;
  if (props.title) el.title = props.title;
  if (props.hidden) el.hidden = true;
  for (const [k, v] of Object.entries(props.attrs ?? {})) el.setAttribute(k, v);
  for (const [name, handler] of Object.entries(props.on ?? {})) {
    if (handler) el.addEventListener(name, handler as EventListener);
  }
  for (const c of children) {
    if (c === null || c === undefined || c === false) continue;
    el.append(typeof c === 'number' ? String(c) : c);
  }
  return el;
}

/**
 * A `<button type="button">` (never a form's submit) with its class, test
 * id and tooltip, as most of the pages' buttons are.
 */
export function button(props: { class: string; testid: string; title: string }, label: string): HTMLButtonElement {
  return h(
    'button',
    { class: props.class, testid: props.testid, attrs: { type: 'button', title: props.title } },
    label,
  );
}

/** Replaces all children of `el`. */
export function setChildren(el: Element, ...children: Array<Node | string>): void {
  el.replaceChildren(...children);
}

/** A statistics tile (label, value, optional unit); `value` is the element to write into. */
export function statTile(label: string, testid: string, unit = ''): { tile: HTMLElement; value: HTMLElement } {
  const value = h('span', { class: 'stat-value', testid }, '–');
  const tile = h(
    'div',
    { class: 'stat' },
    h('span', { class: 'stat-label' }, label),
    value,
    unit ? h('span', { class: 'stat-unit' }, unit) : null,
  );
  return { tile, value };
}
