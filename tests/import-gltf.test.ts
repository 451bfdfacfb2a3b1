/**
 * The page's importer binding (`importGltf`, run by the import worker)
 * against the WASM build in Node, read by the panel's parser: the three
 * example models import with their report, rest pose and templates; a bad
 * file throws the importer's message; options reach the importer. Needs
 * `npm run build:wasm`; the models are the repository's examples (web/public/models).
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { readModel } from '../scripts/lib/models.mjs';
import init, { importGltf } from '../web/src/wasm/pkg/creature_farm.js';
import { creatureNameFor, parseImportResult, templateTaskFiles } from '../web/src/creature/imported-creature';

const model = readModel;

beforeAll(async () => {
  const wasmPath = fileURLToPath(new URL('../web/src/wasm/pkg/creature_farm_bg.wasm', import.meta.url));
  await init({ module_or_path: readFileSync(wasmPath) });
});

describe('importGltf', () => {
  it.each([
    ['RiggedSimple.glb', 2, 2],
    ['RiggedFigure.glb', 19, 15],
    ['spider-animations.glb', 56, 27],
  ])('imports %s: %i bones → %i parts, with rest pose and templates', (file, bones, parts) => {
    const c = parseImportResult(
      importGltf(model(file), JSON.stringify({ name: creatureNameFor(file), fileName: file })),
    );
    expect(c.report.bones).toBe(bones);
    expect(c.report.parts).toBe(parts);
    expect(c.shapes).toHaveLength(parts);
    expect(c.restPoses).toHaveLength(parts * 7);
    // Standing on the ground: no part centre below it.
    for (let i = 0; i < parts; i += 1) expect(c.restPoses[i * 7 + 1]).toBeGreaterThan(0);
    expect(c.templates.map((t) => t.kind)).toEqual(['stand', 'stand-up', 'walk', 'turn', 'raise']);
    // Each template says what it rewards; the feet are parts of the creature.
    for (const t of c.templates) expect(t.description.length).toBeGreaterThan(80);
    for (const f of c.feet) expect(c.partNames).toContain(f);
    const stand = templateTaskFiles(c, c.templates[0]!);
    expect(stand).toMatchObject({ id: `${creatureNameFor(file)}-stand`, builtin: false });
    expect(stand.defaults.creature).toBe(c.name);
  });

  it('throws the importer message for a file that is not glTF', () => {
    expect(() => importGltf(new TextEncoder().encode('hello'), '{}')).toThrow(/not a glTF file/);
    expect(() => importGltf(model('RiggedFigure.glb').subarray(0, 100), '{}')).toThrow(/truncated GLB|announces/);
    expect(() => importGltf(model('RiggedFigure.glb'), '{"merge": 1}')).toThrow(/import options/);
  });

  it('passes the panel options to the importer', () => {
    const opts = (o: object): string => JSON.stringify({ fileName: 'RiggedFigure.glb', ...o });
    const base = parseImportResult(importGltf(model('RiggedFigure.glb'), opts({})));
    const heavy = parseImportResult(importGltf(model('RiggedFigure.glb'), opts({ density: 2000 })));
    expect(heavy.report.massKg).toBeGreaterThan(1.5 * base.report.massKg);
    const coarse = parseImportResult(importGltf(model('spider-animations.glb'), opts({ mergeThreshold: 0.2 })));
    expect(coarse.report.parts).toBeLessThan(27);
    const raise = parseImportResult(importGltf(model('RiggedFigure.glb'), opts({ raisePart: 'arm_joint_r_3' })));
    expect(raise.raisePart).toBe('arm_joint_r_3');
    expect(raise.templates.find((t) => t.kind === 'raise')!.json).toContain('arm_joint_r_3.y');
    expect(() => importGltf(model('RiggedFigure.glb'), opts({ limitScale: 9 }))).toThrow(/limit_scale/);
  });

  it('chooses the finest body detail that holds its rest pose unless a threshold is given', () => {
    const opts = (o: object): string => JSON.stringify({ name: 'dog', fileName: 'dog.glb', scale: 0.259, ...o });
    const auto = parseImportResult(importGltf(model('dog.glb'), opts({})));
    expect(auto.detail).not.toBeNull();
    expect(auto.detail!.holds).toBe(true);
    expect(auto.detail!.mergeThreshold).toBeGreaterThan(0.02);
    expect(auto.detail!.summary).toContain(`merge threshold ${auto.detail!.mergeThreshold}`);
    expect(auto.report.warnings.join('\n')).not.toContain('does not carry its own weight');
    const fine = parseImportResult(importGltf(model('dog.glb'), opts({ mergeThreshold: 0.02 })));
    expect(fine.detail).toBeNull();
    expect(fine.report.parts).toBeGreaterThan(auto.report.parts);
    expect(fine.report.warnings.join('\n')).toContain('does not carry its own weight');
  }, 60_000); // two imports of the dog, each trying body details and stand tips in the physics

  it('names creatures after their files', () => {
    expect(creatureNameFor('My Hero (final).GLB')).toBe('my-hero-final');
    expect(creatureNameFor('###.gltf')).toBe('imported');
  });
});
