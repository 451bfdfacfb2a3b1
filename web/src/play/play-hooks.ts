/**
 * The shared creature view's read-only test hooks (`window.__play`): where
 * the page is (loading, shown, problem) and what the 3D view draws, so the
 * browser tests read state instead of scraping pixels.
 */
import type { SceneStats } from '../protocol/render';
import type { SceneView } from '../scene/scene-view';

export type PlayState = 'loading' | 'shown' | 'problem';

export interface PlayHooks {
  state: PlayState;
  readonly scene: SceneStats | null;
}

declare global {
  interface Window {
    __play?: PlayHooks;
  }
}

/** Installs the hooks; `remove` takes them down with the page. */
export function playHooks(scene: () => SceneView | null): PlayHooks & { remove(): void } {
  const hooks = {
    state: 'loading' as PlayState,
    get scene() {
      return scene()?.info ?? null;
    },
    remove() {
      if (window.__play === hooks) delete window.__play;
    },
  };
  window.__play = hooks;
  return hooks;
}
