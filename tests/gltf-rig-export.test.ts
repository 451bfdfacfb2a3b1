/**
 * Clips for the original rig (issue 10 §5), checked rather than assumed:
 * against the WASM build in Node, each example model (web/public/models:
 * RiggedFigure, the spider with its 10 clips and a material extension,
 * RiggedSimple whose bones are `matrix` nodes) is imported with
 * `importGltf`, evolves its *stand* template for two small generations,
 * and its champion is exported on the ORIGINAL model with
 * `exportRigAnimation` (`scripts/lib/rig-export.mjs`). The Khronos
 * validator must report 0 errors; the model's own meshes, skins, materials
 * and clips must all still be there; three.js's GLTFLoader must load it,
 * and at every recorded frame each followed bone's WORLD rotation (the new
 * clip playing) must match the replay's body rotation times the bind
 * offset within 0.5° (within float32 rounding with reduction off), and
 * dropping the bind offsets from the expectation must fail that check. A
 * model that is not the creature's is refused by its hash.
 * Needs `npm run build:wasm`.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadGlb, rigErrors, validatorErrors } from '../scripts/lib/gltf-check.mjs';
import { readModel } from '../scripts/lib/models.mjs';
import { evolveImportedStand } from '../scripts/lib/rig-export.mjs';
import init, { importGltf, SimEnvironment } from '../web/src/wasm/pkg/creature_farm.js';

const model = readModel;

beforeAll(async () => {
  await init({ module_or_path: readFileSync(fileURLToPath(new URL('../web/src/wasm/pkg/creature_farm_bg.wasm', import.meta.url))) });
});

type Json = Record<string, unknown>;
const json = (g: unknown): Json => (g as { parser: { json: Json } }).parser.json;
const names = (g: { animations: { name: string }[] }): string[] => g.animations.map((a) => a.name);

describe('glTF clip on the original rig', () => {
  it.each([
    ['RiggedFigure.glb', 'RiggedSimple.glb'],
    ['spider-animations.glb', 'RiggedFigure.glb'],
    ['RiggedSimple.glb', 'spider-animations.glb'],
  ])('%s: validates, keeps the model and drives every followed bone within 0.5°', async (file, other) => {
    const bytes = model(file);
    const { env, creature, report, stand, poses, dt } = evolveImportedStand({ importGltf, SimEnvironment }, bytes, file, { population: 8, generations: 2, seed: 3 });
    const original = await loadGlb(bytes);
    for (const [tolMm, tolDeg, within] of [
      [1, 0.5, 0.5],
      [0, 0, 0.02],
    ] as const) {
      const glb = env.exportRigAnimation(bytes, 0, tolMm, tolDeg);
      const validated = await validatorErrors(glb);
      expect(validated.errors).toEqual([]);
      expect(validated.count).toBe(0);
      const gltf = await loadGlb(glb);
      // The model as loaded, plus one clip.
      for (const key of ['meshes', 'skins', 'materials', 'nodes']) expect((json(gltf)[key] as unknown[]).length).toBe((json(original)[key] as unknown[]).length);
      expect(json(gltf).meshes).toEqual(json(original).meshes);
      expect(json(gltf).skins).toEqual(json(original).skins);
      expect(names(gltf)).toEqual([...names(original), stand.name]);
      const e = await rigErrors(gltf, poses, creature, dt, 1, stand.name);
      expect(e.bones).toBe(report.parts);
      expect(e.samples).toBeGreaterThan(e.bones * 100);
      expect(e.deg).toBeLessThanOrEqual(within);
      // Positions follow too (the reduction also bounds each bone's lever).
      expect(e.mm).toBeLessThan(tolMm === 0 ? 0.1 : 1.5);
      if (tolMm === 0) {
        // The check sees a wrong rig: without the bind offsets it is far off.
        const noOffsets = { ...creature, parts: creature.parts.map((p) => (p.bone ? { ...p, bone: { ...p.bone, offset: { translation: [0, 0, 0], rotation: [0, 0, 0, 1] } } } : p)) };
        expect((await rigErrors(gltf, poses, noOffsets, dt, 10, stand.name)).deg).toBeGreaterThan(5);
      }
    }
    expect(() => env.exportRigAnimation(model(other), 0, 1, 0.5)).toThrow(/not the one the creature 'figure' was imported from/);
    env.free();
  }, 180_000);
});
