import { describe, expect, it } from 'vitest';
import { shortcutFor, type KeyLike } from '../web/src/farm/shortcuts';

const key = (k: string, over: Partial<KeyLike> = {}): KeyLike => ({
  key: k,
  ctrlKey: false,
  metaKey: false,
  altKey: false,
  targetTag: 'BODY',
  targetEditable: false,
  ...over,
});

describe('keyboard shortcuts', () => {
  it('maps the documented keys', () => {
    expect(shortcutFor(key(' '))).toBe('toggle-run');
    expect(shortcutFor(key('n'))).toBe('step');
    expect(shortcutFor(key('T'))).toBe('toggle-speed');
    expect(shortcutFor(key('f'))).toBe('toggle-follow');
    expect(shortcutFor(key('v'))).toBe('frame-view');
    expect(shortcutFor(key('x'))).toBeNull();
  });

  it('leaves typing alone', () => {
    expect(shortcutFor(key(' ', { targetEditable: true }))).toBeNull();
    expect(shortcutFor(key('n', { targetTag: 'INPUT' }))).toBeNull();
    expect(shortcutFor(key('t', { targetTag: 'SELECT' }))).toBeNull();
    expect(shortcutFor(key('n', { ctrlKey: true }))).toBeNull();
    // A focused button handles Space itself.
    expect(shortcutFor(key(' ', { targetTag: 'BUTTON' }))).toBeNull();
  });
});
