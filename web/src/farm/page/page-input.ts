/**
 * The farm page's input that belongs to no panel: the keyboard shortcuts
 * (`shortcuts.ts`) and a file dropped anywhere on the page (a run continues
 * here, a genome file replays in the play view), unless a nested drop zone
 * took it. Both only ask the page's actions and the panels' small interfaces.
 */
import { droppedKind } from '../run-files';
import { shortcutFor } from '../shortcuts';
import type { FarmContext } from './context';

/** What the shortcuts ask of the panels. */
export interface ShortcutTargets {
  toggleFollow(): void;
  frameView(): void;
}

/** Listens for drops on `container` and keys on the window; returns the function that stops listening. */
export function installPageInput(container: HTMLElement, ctx: FarmContext, panels: ShortcutTargets): () => void {
  const { actions } = ctx;
  const onDragOver = (e: DragEvent): void => {
    if (!e.defaultPrevented && e.dataTransfer?.types.includes('Files')) e.preventDefault();
  };
  const onDrop = (e: DragEvent): void => {
    if (e.defaultPrevented) return;
    const file = e.dataTransfer?.files[0];
    if (!file) return;
    e.preventDefault();
    const kind = droppedKind(file.name);
    if (kind === 'run') void actions.openRunFile(file);
    else if (kind === 'genome') {
      const task = ctx.selected?.settings.files.id ?? 'quadbot-stand';
      location.hash = `#/play?src=${encodeURIComponent(URL.createObjectURL(file))}&task=${task}`;
    } else
      actions.showError(
        `Could not open ${file.name}`,
        'drop a .run.json (the run continues here) or a .genome.json (it replays in the shared creature view).',
      );
  };
  const onKey = (e: KeyboardEvent): void => {
    const target = e.target instanceof HTMLElement ? e.target : null;
    const action = shortcutFor({
      key: e.key,
      ctrlKey: e.ctrlKey,
      metaKey: e.metaKey,
      altKey: e.altKey,
      targetTag: target?.tagName ?? '',
      targetEditable: Boolean(target?.isContentEditable || target?.closest('.cm-editor')),
    });
    if (!action) return;
    e.preventDefault();
    switch (action) {
      case 'toggle-run':
        actions.toggleRun();
        break;
      case 'step':
        actions.step();
        break;
      case 'toggle-speed':
        actions.setMode(ctx.selected?.model.mode === 'watch' ? 'turbo' : 'watch');
        break;
      case 'toggle-follow':
        panels.toggleFollow();
        break;
      case 'frame-view':
        panels.frameView();
        break;
    }
  };
  container.addEventListener('dragover', onDragOver);
  container.addEventListener('drop', onDrop);
  window.addEventListener('keydown', onKey);
  return () => {
    window.removeEventListener('keydown', onKey);
    container.removeEventListener('dragover', onDragOver);
    container.removeEventListener('drop', onDrop);
  };
}
