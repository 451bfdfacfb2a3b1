/**
 * The page's store of imported models (`web/src/farm/imported-models.ts`):
 * *Export animation* finds an imported creature's model by the creature's
 * `source.hash`; built-in creatures have none; only the last few models are
 * kept.
 */
import { describe, expect, it } from 'vitest';
import { creatureModelHash, ImportedModels, MAX_KEPT_MODELS } from '../web/src/farm/imported-models';

const creature = (source: unknown): string => JSON.stringify({ name: 'x', source, parts: [] });

describe('imported models', () => {
  it('reads the hash of an imported creature only', () => {
    expect(creatureModelHash(creature({ file: 'a.glb', hash: '0123456789abcdef' }))).toBe('0123456789abcdef');
    expect(creatureModelHash(JSON.stringify({ name: 'quadbot', parts: [] }))).toBeNull();
    expect(creatureModelHash(creature({ hash: 'ABC' }))).toBeNull();
    expect(creatureModelHash('not json')).toBeNull();
  });

  it('keeps the newest models by hash', () => {
    const m = new ImportedModels();
    for (let i = 0; i < MAX_KEPT_MODELS + 2; i += 1) m.add(`h${i}`, { name: `${i}.glb`, bytes: new ArrayBuffer(i) });
    expect(m.get('h0')).toBeUndefined();
    expect(m.get('h1')).toBeUndefined();
    expect(m.get(`h${MAX_KEPT_MODELS + 1}`)?.name).toBe(`${MAX_KEPT_MODELS + 1}.glb`);
    // Re-adding a model makes it the newest again.
    m.add('h2', { name: 'again.glb', bytes: new ArrayBuffer(1) });
    m.add('h9', { name: '9.glb', bytes: new ArrayBuffer(1) });
    expect(m.get('h2')?.name).toBe('again.glb');
    expect(m.get('h3')).toBeUndefined();
  });
});
