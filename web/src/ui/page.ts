/**
 * What a page of the app is: a path in the URL hash (`#/xor`), a title for
 * the navigation, and a mount function that builds the page into a
 * container and returns how to take it down (stop workers, free WASM).
 * New pages (the creature playground, …) add one entry to `PAGES` in main.ts.
 */
export interface PageDefinition {
  /** URL hash path without `#/`, e.g. `xor`. */
  path: string;
  /** Navigation label. */
  title: string;
  /** False for pages reached only by links (the shared creature view): not in the navigation. */
  inNav?: boolean;
  /** Builds the page into `container`; returns its cleanup. */
  mount: (container: HTMLElement) => () => void;
}

/** The page for a location hash, or the first page when none matches. */
export function pageForHash<P extends Pick<PageDefinition, 'path'>>(pages: readonly P[], hash: string): P | undefined {
  const path = hash.replace(/^#\/?/, '').split(/[?/]/)[0] ?? '';
  return pages.find((p) => p.path === path) ?? pages[0];
}
