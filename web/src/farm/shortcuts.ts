/**
 * Keyboard shortcuts of the farm page. Space pauses and resumes, N runs one
 * generation, T switches between watch and turbo, F toggles following the
 * champion, V re-frames the camera. Keys typed into a text field or the
 * evaluator editor are theirs, never shortcuts. Pure mapping, unit-tested.
 */

/** What a shortcut does. */
export type FarmAction = 'toggle-run' | 'step' | 'toggle-speed' | 'toggle-follow' | 'frame-view';

/** The parts of a KeyboardEvent the mapping looks at. */
export interface KeyLike {
  key: string;
  ctrlKey: boolean;
  metaKey: boolean;
  altKey: boolean;
  /** Tag name of the focused element, upper case (`INPUT`, `TEXTAREA`, …). */
  targetTag: string;
  /** True when the focus is in an editable element (CodeMirror's content is contenteditable). */
  targetEditable: boolean;
}

/** Shortcut list for the help line: key and what it does. */
export const SHORTCUTS: ReadonlyArray<[string, string]> = [
  ['Space', 'start / pause'],
  ['N', 'one generation'],
  ['T', 'watch ↔ turbo'],
  ['F', 'follow champion'],
  ['V', 'frame the view'],
];

const TYPING_TAGS = new Set(['INPUT', 'TEXTAREA', 'SELECT']);

/** The action for a key press, or null when it is not a shortcut here. */
export function shortcutFor(e: KeyLike): FarmAction | null {
  if (e.ctrlKey || e.metaKey || e.altKey) return null;
  if (e.targetEditable || TYPING_TAGS.has(e.targetTag)) return null;
  switch (e.key) {
    case ' ':
      return e.targetTag === 'BUTTON' ? null : 'toggle-run';
    case 'n':
    case 'N':
      return 'step';
    case 't':
    case 'T':
      return 'toggle-speed';
    case 'f':
    case 'F':
      return 'toggle-follow';
    case 'v':
    case 'V':
      return 'frame-view';
    default:
      return null;
  }
}
