/**
 * Animation export, checked rather than assumed (issue 9 §4): against the
 * WASM build in Node, a quadbot-stand run of two small generations exports
 * its champion with `exportAnimation`; the Khronos validator (npm
 * `gltf-validator`) must report 0 errors, and three.js's GLTFLoader must load
 * it back with every part's pose, sampled through an AnimationMixer at the
 * recorded frames, within the reduction tolerance (1 mm, 0.5°) of the
 * recorded replay (`recordChampion()`), and within float32 rounding of it
 * with reduction off.
 * Needs the WASM build (`npm run build:wasm`).
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadGlb, poseErrors, validatorErrors } from '../scripts/lib/gltf-check.mjs';
import { evolveHere } from '../scripts/lib/rig-export.mjs';
import init, { SimEnvironment } from '../web/src/wasm/pkg/creature_farm.js';

const creatures = (file: string): string =>
  readFileSync(fileURLToPath(new URL(`../web/public/creatures/${file}`, import.meta.url)), 'utf8');

beforeAll(async () => {
  await init({
    module_or_path: readFileSync(fileURLToPath(new URL('../web/src/wasm/pkg/creature_farm_bg.wasm', import.meta.url))),
  });
});

/** A quadbot-stand run of `generations` generations (population 6), evaluated here. */
function evolved(generations: number): SimEnvironment {
  return evolveHere(
    new SimEnvironment(
      creatures('quadbot-stand.task.json'),
      creatures('quadbot.creature.json'),
      1,
      '{"population_size": 6}',
    ),
    generations,
  );
}

describe('glTF animation export', () => {
  it('validates with 0 errors and replays the recorded poses within the tolerances', async () => {
    const env = evolved(2);
    const parts = env.partCount();
    const dt = env.dtSeconds();
    const poses = env.recordChampion();
    for (const [tolMm, tolDeg] of [
      [1, 0.5],
      [0, 0],
    ] as const) {
      const bytes = env.exportAnimation(0, tolMm, tolDeg);
      const report = await validatorErrors(bytes);
      expect(report.errors).toEqual([]);
      expect(report.count).toBe(0);
      const gltf = await loadGlb(bytes);
      expect(gltf.animations).toHaveLength(1);
      const e = await poseErrors(gltf, poses, parts, dt, 1);
      expect(e.samples).toBeGreaterThan(parts * 10);
      // float32 keys and times: a hundredth of a millimetre or degree at most.
      expect(e.mm).toBeLessThanOrEqual(tolMm + 0.01);
      expect(e.deg).toBeLessThanOrEqual(tolDeg + 0.01);
    }
    // 30 fps: fewer keys, still valid.
    const at30 = env.exportAnimation(30, 1, 0.5);
    expect((await validatorErrors(at30)).count).toBe(0);
    env.free();
  }, 60_000);
});
