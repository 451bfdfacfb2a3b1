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
 * Clips engines accept (issue 20): only a root bone (no followed ancestor)
 * has a translation channel, every skin bone keeps its rest length at
 * every frame (float precision), and each bone's position stays within
 * 1 cm per metre of the body's size of its body's. A loop, in place, goes
 * into the file the first export wrote (two clips in one file): its
 * duration is the period the engine reports, it plays the cut recording
 * within the same bounds plus the closure it blends out, and a second clip of the same name is refused.
 * Needs `npm run build:wasm`.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import {
  boneLengthChange,
  jointDrift,
  jointWorlds,
  loadGlb,
  restSpan,
  rigErrors,
  rootPart,
  shapedRecording,
  skinJoints,
  translatedNodes,
  validatorErrors,
} from '../scripts/lib/gltf-check.mjs';
import { readModel } from '../scripts/lib/models.mjs';
import { evolveImportedStand } from '../scripts/lib/rig-export.mjs';
import init, { importGltf, SimEnvironment } from '../web/src/wasm/pkg/creature_farm.js';

const model = readModel;

beforeAll(async () => {
  await init({
    module_or_path: readFileSync(fileURLToPath(new URL('../web/src/wasm/pkg/creature_farm_bg.wasm', import.meta.url))),
  });
});

type Json = Record<string, unknown>;
const json = (g: unknown): Json => (g as { parser: { json: Json } }).parser.json;
const names = (g: { animations: { name: string }[] }): string[] => g.animations.map((a) => a.name);
type Creature = { parts: Array<{ bone?: { node: number } }>; source: { unit_scale: number } };

/** The followed nodes with no followed ancestor: the only ones a clip may translate. */
function rootBones(g: unknown, creature: Creature): number[] {
  const nodes = json(g).nodes as Array<{ children?: number[] }>;
  const parent = new Map<number, number>();
  nodes.forEach((n, i) => (n.children ?? []).forEach((c) => parent.set(c, i)));
  const followed = new Set(creature.parts.flatMap((p) => (p.bone ? [p.bone.node] : [])));
  return [...followed].filter((n) => {
    for (let up = parent.get(n); up !== undefined; up = parent.get(up)) if (followed.has(up)) return false;
    return true;
  });
}

/** The body's size (m): the largest distance between two skin joints at rest. */
async function bodySizeM(glb: Uint8Array, creature: Creature): Promise<number> {
  return (await restSpan(await loadGlb(glb))) * creature.source.unit_scale;
}

describe('glTF clip on the original rig', () => {
  it.each([
    ['RiggedFigure.glb', 'RiggedSimple.glb'],
    ['spider-animations.glb', 'RiggedFigure.glb'],
    ['RiggedSimple.glb', 'spider-animations.glb'],
  ])(
    '%s: validates, keeps the model and drives every followed bone within 0.5°',
    async (file, other) => {
      const bytes = model(file);
      const { env, creature, report, stand, poses, dt } = evolveImportedStand(
        { importGltf, SimEnvironment },
        bytes,
        file,
        { population: 8, generations: 2, seed: 3 },
      );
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
        for (const key of ['meshes', 'skins', 'materials', 'nodes'])
          expect((json(gltf)[key] as unknown[]).length).toBe((json(original)[key] as unknown[]).length);
        expect(json(gltf).meshes).toEqual(json(original).meshes);
        expect(json(gltf).skins).toEqual(json(original).skins);
        expect(names(gltf)).toEqual([...names(original), stand.name]);
        const e = await rigErrors(gltf, poses, creature, dt, 1, stand.name);
        expect(e.bones).toBe(report.parts);
        expect(e.samples).toBeGreaterThan(e.bones * 100);
        expect(e.deg).toBeLessThanOrEqual(within);
        // Positions follow within 1 cm per metre of body beyond what the
        // physics' joints drift (bone lengths are the rest lengths).
        const drift = await jointDrift(await loadGlb(bytes), poses, creature);
        expect(e.mm).toBeLessThan(10 * (await bodySizeM(glb, creature)) + 1000 * drift);
        // Translation only on root bones.
        const clip = (
          json(gltf).animations as Array<{ name: string; channels: Array<{ target: { node: number; path: string } }> }>
        ).find((a) => a.name === stand.name);
        const moved = new Set(clip?.channels.filter((c) => c.target.path === 'translation').map((c) => c.target.node));
        expect([...moved].sort()).toEqual(rootBones(gltf, creature).sort());
        const fresh = await loadGlb(glb);
        const joints = await skinJoints(fresh);
        const rest = jointWorlds(fresh, joints, null, [0])[0] ?? {};
        const three = fresh.animations.find((a) => a.name === stand.name) ?? null;
        const frames = jointWorlds(
          fresh,
          joints,
          three,
          Array.from({ length: 50 }, (_, i) => (i / 49) * (three?.duration ?? 0)),
        );
        expect(
          boneLengthChange(fresh, joints, rest, frames, translatedNodes(fresh, stand.name)) *
            creature.source.unit_scale,
        ).toBeLessThan(1e-5); // float32 precision: 0.01 mm
        if (tolMm === 0) {
          // The check sees a wrong rig: without the bind offsets it is far off.
          const noOffsets = {
            ...creature,
            parts: creature.parts.map((p) =>
              p.bone ? { ...p, bone: { ...p.bone, offset: { translation: [0, 0, 0], rotation: [0, 0, 0, 1] } } } : p,
            ),
          };
          expect((await rigErrors(gltf, poses, noOffsets, dt, 10, stand.name)).deg).toBeGreaterThan(5);
        }
      }
      expect(() => env.exportRigAnimation(model(other), 0, 1, 0.5)).toThrow(
        /not the one the creature 'figure' was imported from/,
      );

      // A loop in place, added to the file the first export wrote.
      const first = env.exportRigAnimation(bytes, 0, 1, 0.5);
      const both = env.exportRigAnimation(
        first,
        0,
        1,
        0.5,
        JSON.stringify({ loop: true, inPlace: true, name: 'loop' }),
      );
      const r = JSON.parse(env.exportReport()) as {
        note: string;
        inPlace: boolean;
        loop: { start: number; period: number; closureDeg: number; closureM: number };
      };
      expect(r.inPlace).toBe(true);
      expect(r.note).toMatch(/a loop of \d+ frames .* closing within .*; in place/);
      expect((await validatorErrors(both)).count).toBe(0);
      const g2 = await loadGlb(both);
      expect(names(g2)).toEqual([...names(original), stand.name, 'loop']);
      const loop = g2.animations.find((a) => a.name === 'loop');
      expect(loop?.duration).toBeCloseTo(r.loop.period * dt, 5);
      const cut = shapedRecording(poses, creature.parts.length, rootPart(creature), r.loop, true);
      // The loop's closure is blended out over the loop: relative to the root
      // no part moves by more than it, and the root tilts by at most its angle.
      const e = await rigErrors(g2, cut, creature, dt, 1, 'loop');
      const size = await bodySizeM(both, creature);
      const tilt = (r.loop.closureDeg * Math.PI) / 180;
      expect(e.deg).toBeLessThanOrEqual(0.5 + 2 * r.loop.closureDeg);
      expect(e.mm).toBeLessThan(
        10 * size + 1000 * ((await jointDrift(await loadGlb(bytes), cut, creature)) + r.loop.closureM + size * tilt),
      );
      expect(() => env.exportRigAnimation(both, 0, 1, 0.5, JSON.stringify({ name: 'loop' }))).toThrow(
        /already has a clip named 'loop'/,
      );
      expect(() => env.exportRigAnimation(both, 0, 1, 0.5, JSON.stringify({ looping: true }))).toThrow(
        /unknown field `looping`/,
      );
      env.free();
    },
    180_000,
  );
});
