/**
 * The clip choices *Export animation* offers in the farm and the shared
 * view (issue 20): *Loop* (whole cycles of the steady gait, the last frame
 * flowing into the first), *In place* (the root's horizontal travel left
 * out, for an engine that drives root motion) and the clip's name (blank:
 * the task's). The engine cuts and names the clip; this only asks.
 */
import { MAX_CLIP_NAME_CHARS, type ClipChoice } from '../protocol/env';
import { h } from './dom';

export interface ClipOptions {
  element: HTMLElement;
  /** What the fields say now. */
  choice(): ClipChoice;
}

/** The fields, their test ids `<prefix>-loop`, `<prefix>-in-place`, `<prefix>-name`. */
export function clipOptions(prefix: string): ClipOptions {
  const loop = h('input', { testid: `${prefix}-loop`, attrs: { type: 'checkbox' } });
  const inPlace = h('input', { testid: `${prefix}-in-place`, attrs: { type: 'checkbox' } });
  const name = h('input', {
    testid: `${prefix}-name`,
    attrs: {
      type: 'text',
      maxlength: String(MAX_CLIP_NAME_CHARS),
      placeholder: 'the task’s name',
      'aria-label': 'Clip name',
    },
  });
  const element = h(
    'div',
    { class: 'clip-options' },
    h(
      'div',
      { class: 'check-row' },
      h(
        'label',
        {
          class: 'check',
          title: 'Whole cycles of the champion’s steady gait, cut so that the last frame flows into the first',
        },
        loop,
        'Loop',
      ),
      h(
        'label',
        { class: 'check', title: 'Leave the root’s horizontal travel out (root motion for the engine to drive)' },
        inPlace,
        'In place',
      ),
    ),
    h('label', { class: 'field take-home-fps' }, h('span', { class: 'field-label' }, 'Clip name'), name),
  );
  return { element, choice: () => ({ loop: loop.checked, inPlace: inPlace.checked, name: name.value.trim() }) };
}
