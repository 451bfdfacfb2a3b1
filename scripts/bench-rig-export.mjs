#!/usr/bin/env node
// `npm run bench:rig-export`: clips for the original rig (issue 10 §5) on the
// WASM build in Node. For each example model (web/public/models) the stand
// template of its import evolves 10 generations (population 20, seed 1), and
// the champion is exported on the original model (`exportRigAnimation`) at
// the default reduction (1 mm, 0.5°) and without reduction. Per model: the
// model's and the export's bytes, the export's wall time, the Khronos
// validator's error count, and the largest world rotation (°) and position
// (mm) error of the followed bones played back by three.js against the
// replay. The last line of the output is one JSON object.
//
// Needs the WASM build (`npm run build:wasm`).

import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { loadGlb, rigErrors, validatorErrors } from './lib/gltf-check.mjs';
import { readModel } from './lib/models.mjs';
import { evolveImportedStand } from './lib/rig-export.mjs';
import { ROOT, info, runMain, section } from './lib/run.mjs';

const MODELS = ['RiggedSimple.glb', 'RiggedFigure.glb', 'spider-animations.glb'];

runMain('bench:rig-export', async () => {
  const wasm = await import(pathToFileURL(join(ROOT, 'web', 'src', 'wasm', 'pkg', 'creature_farm.js')).href);
  wasm.initSync({ module: readFileSync(join(ROOT, 'web', 'src', 'wasm', 'pkg', 'creature_farm_bg.wasm')) });
  const models = [];
  for (const file of MODELS) {
    section(file);
    const bytes = readModel(file);
    const run = evolveImportedStand(wasm, bytes, file, { population: 20, generations: 10, seed: 1 });
    const row = {
      file,
      model_bytes: bytes.length,
      bones_driven: run.report.parts,
      frames: run.poses.length / (run.creature.parts.length * 7),
    };
    for (const [label, mm, deg] of [
      ['reduced', 1, 0.5],
      ['all_keys', 0, 0],
    ]) {
      const t0 = performance.now();
      const glb = run.env.exportRigAnimation(bytes, 0, mm, deg);
      const ms = performance.now() - t0;
      const validator = await validatorErrors(glb);
      const e = await rigErrors(await loadGlb(glb), run.poses, run.creature, run.dt, 1, run.stand.name);
      row[label] = {
        glb_bytes: glb.length,
        export_ms: Number(ms.toFixed(1)),
        validator_errors: validator.count,
        max_rotation_error_deg: Number(e.deg.toFixed(4)),
        max_position_error_mm: Number(e.mm.toFixed(3)),
      };
      info(
        `${label}: ${glb.length} bytes in ${ms.toFixed(1)} ms, ${validator.count} validator errors, ${e.deg.toFixed(3)}° / ${e.mm.toFixed(2)} mm over ${e.samples} bone samples`,
      );
    }
    run.env.free();
    models.push(row);
  }
  console.log(JSON.stringify({ models }));
});
