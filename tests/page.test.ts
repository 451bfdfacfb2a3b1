import { describe, expect, it } from 'vitest';
import { pageForHash } from '../web/src/ui/page';

const pages = [{ path: 'xor' }, { path: 'playground' }];

describe('hash routing', () => {
  it('finds pages by hash path', () => {
    expect(pageForHash(pages, '#/playground')?.path).toBe('playground');
    expect(pageForHash(pages, '#/xor?seed=3')?.path).toBe('xor');
    expect(pageForHash(pages, '#playground/task')?.path).toBe('playground');
  });

  it('falls back to the first page', () => {
    expect(pageForHash(pages, '')?.path).toBe('xor');
    expect(pageForHash(pages, '#/nowhere')?.path).toBe('xor');
    expect(pageForHash([], '#/xor')).toBeUndefined();
  });
});
