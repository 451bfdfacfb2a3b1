/**
 * Entry point of the Creature Farm web app: the shell (brand, navigation)
 * and hash routing between pages. Each page owns its workers and is
 * unmounted (workers terminated) when the user navigates away.
 */
import './ui/theme.css';
import { h, setChildren } from './ui/dom';
import { pageForHash, type PageDefinition } from './ui/page';
import { farmPage } from './farm/page/farm-page';
import { playPage } from './play/play-page';
import { xorPage } from './xor/xor-page';

/** Every page, in navigation order; the first is the default. */
const PAGES: readonly PageDefinition[] = [farmPage, xorPage, playPage];

function start(): void {
  const app = document.getElementById('app');
  if (!app) throw new Error('index.html has no #app element');

  const nav = h('nav', { class: 'nav', attrs: { 'aria-label': 'Pages' } });
  const main = h('main', { class: 'content', id: 'content' });
  setChildren(
    app,
    h(
      'header',
      { class: 'topbar' },
      h(
        'a',
        { class: 'brand', attrs: { href: '#/' } },
        h('span', { class: 'brand-mark', attrs: { 'aria-hidden': 'true' } }),
        'Creature Farm',
      ),
      nav,
      h('span', { class: 'tagline' }, 'NEAT evolves brains for simulated creatures'),
    ),
    main,
  );

  let unmount: (() => void) | null = null;
  let current: PageDefinition | undefined;
  /** The options part (`?…`) of the hash the current page was mounted with. */
  let currentHash = '';

  function route(): void {
    const page = pageForHash(PAGES, location.hash);
    // Same page with other options in the URL (`#/farm?task=…`): mount it afresh with them.
    const q = location.hash.indexOf('?');
    const key = q >= 0 ? location.hash.slice(q) : '';
    if (!page || (page === current && key === currentHash)) return;
    unmount?.();
    current = page;
    currentHash = key;
    setChildren(
      nav,
      ...PAGES.filter((p) => p.inNav !== false).map((p) =>
        h(
          'a',
          {
            class: p === page ? 'nav-link active' : 'nav-link',
            attrs: { href: `#/${p.path}`, ...(p === page ? { 'aria-current': 'page' } : {}) },
          },
          p.title,
        ),
      ),
    );
    document.title = `${page.title} · Creature Farm`;
    unmount = page.mount(main);
  }

  window.addEventListener('hashchange', route);
  route();
}

start();
