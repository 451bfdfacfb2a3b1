/**
 * The page's store of imported models (`web/src/farm/model-store.ts`): the 3D
 * view and *Export animation* find an imported creature's model by the
 * creature's `source.hash`; built-in creatures have none; only the last few
 * models are kept, and the view hears of each new one.
 */
import { describe, expect, it } from 'vitest';
import { creatureModelHash, MAX_STORED_MODELS, ModelStore } from '../web/src/farm/model-store';

const bone = { node: 1, offset: { translation: [0, 0, 0], rotation: [0, 0, 0, 1] } };
const creature = (source: unknown, parts: unknown[] = [{ name: 'root', bone }]): string =>
  JSON.stringify({ name: 'x', source, parts });
const source = { file: 'a.glb', hash: '0123456789abcdef', bytes: 1024 };

describe('imported models', () => {
  it('reads the hash of an imported creature only', () => {
    expect(creatureModelHash(creature(source))).toBe('0123456789abcdef');
    expect(creatureModelHash(JSON.stringify({ name: 'quadbot', parts: [] }))).toBeNull();
    expect(creatureModelHash(creature({ ...source, hash: 'ABC' }))).toBeNull();
    // A source whose bone binding does not read has no rig to export on.
    expect(creatureModelHash(creature(source, [{ name: 'root' }]))).toBeNull();
    expect(creatureModelHash('not json')).toBeNull();
  });

  it('keeps the newest models by hash and tells its listeners', () => {
    const m = new ModelStore();
    const heard: string[] = [];
    m.listen((hash) => heard.push(hash));
    for (let i = 0; i < MAX_STORED_MODELS + 2; i += 1) m.put(`h${i}`, `${i}.glb`, new ArrayBuffer(i));
    expect(m.get('h0')).toBeNull();
    expect(m.get('h1')).toBeNull();
    expect(m.get(`h${MAX_STORED_MODELS + 1}`)?.file).toBe(`${MAX_STORED_MODELS + 1}.glb`);
    // Putting a model again makes it the newest.
    m.put('h2', 'again.glb', new ArrayBuffer(1));
    m.put('h9', '9.glb', new ArrayBuffer(1));
    expect(m.get('h2')?.file).toBe('again.glb');
    expect(m.get('h3')).toBeNull();
    expect(heard.at(-1)).toBe('h9');
    expect(heard).toHaveLength(MAX_STORED_MODELS + 4);
  });
});
