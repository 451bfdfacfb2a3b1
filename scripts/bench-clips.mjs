#!/usr/bin/env node
// `npm run bench:clips` (issue 20): clips an animator keeps, checked in a
// real consumer. For each rigged example model (web/public/models) the
// import's stand and walk templates evolve (WASM build in Node, seed 1),
// and three clips go into ONE file on the original model, each export
// adding to the file the last one wrote: `stand` (the whole episode),
// `walk` (a loop cut from the walk champion) and `walk-in-place` (the same
// loop without the root's horizontal travel). For every clip, and for the
// model's own first clip (the harness's own check: a DCC tool's clip must
// agree between Blender and three.js too):
//   validator_errors        the Khronos validator's errors of the file
//   bone_length_change_max  the largest change of any skin bone's length
//                           over the clip (mm at the creature's scale)
//   three_vs_physics_deg/mm three.js (GLTFLoader + AnimationMixer, play
//                           once and clamp) against the replay: followed
//                           bones' world rotation and position
//   blender_vs_three_mm     Debian's Blender (its own glTF importer, run
//                           headless by scripts/lib/blender-sample.py): every
//                           bone's world head against three.js's, at 41 times
//   loop_closure_deg/mm     a loop's last pose against its first, relative
//                           to the root bone
//   frames, bytes           the clip's key frames; the file's size after it
// The last line of the output is one JSON object `{"clips": [...]}`; with
// `--absorb-sweep` also `"absorb": [{model, champion, errors: [{absorb_deg,
// deg, mm}]}]`: each champion exported with the
// absorbing turn (`absorbDeg`) at 0, 0.25 (the default), 1, 3 and 10°, and
// three.js's rotation and position error against the physics for each, the
// trade between exact rotations and following the bodies' positions.
//
// Blender is a large install and stays out of `npm test`: when `blender` is
// missing this installs it (`apt-get install blender python3-numpy`, as root)
// and says so; `--no-blender` skips that column (null).
//
// Usage: node scripts/bench-clips.mjs [--models A.glb,B.glb] [--generations N]
//   [--population N (0: the template's own)] [--offered-scale (import at the
//   scale the size check offers, as a user would)] [--until-solved (stop each
//   evolution at its first solved champion)] [--no-blender] [--absorb-sweep]
// Needs the WASM build (`npm run build:wasm`).

import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import {
  boneLengthChange,
  jointWorlds,
  loadGlb,
  loopClosure,
  rigErrors,
  rootPart,
  shapedRecording,
  skinJoints,
  translatedNodes,
  validatorErrors,
} from './lib/gltf-check.mjs';
import { MODEL_FILES, readModel } from './lib/models.mjs';
import { evolveImported } from './lib/rig-export.mjs';
import { ROOT, StepError, info, probe, runMain, section, warn } from './lib/run.mjs';

/** Times Blender and three.js are compared at, per clip. */
const BLENDER_SAMPLES = 41;
const BLENDER_SCRIPT = join(ROOT, 'scripts', 'lib', 'blender-sample.py');

function option(name, fallback) {
  const i = process.argv.indexOf(name);
  if (i < 0) return fallback;
  const v = process.argv[i + 1];
  if (v === undefined) throw new StepError(`${name} needs a value`);
  return v;
}

function count(name, fallback, least = 1) {
  const v = Number(option(name, String(fallback)));
  if (!Number.isInteger(v) || v < least) throw new StepError(`${name} takes a whole number of at least ${least}`);
  return v;
}

/** `blender` on the PATH, installed with apt when missing (and said so); null when that fails. */
function blenderCommand() {
  if (probe('blender', ['--version'])) return 'blender';
  warn(
    'blender is not installed: installing Debian’s blender and python3-numpy (apt-get, about 700 MB; kept out of npm test)',
  );
  const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
  const apt = (args) => spawnSync('apt-get', args, { stdio: 'inherit', env }).status === 0;
  if (
    !apt(['install', '-y', '--no-install-recommends', 'blender', 'python3-numpy']) &&
    !(apt(['update']) && apt(['install', '-y', '--no-install-recommends', 'blender', 'python3-numpy']))
  ) {
    warn('could not install blender (not root, or no network): blender_vs_three_mm is null');
    return null;
  }
  return probe('blender', ['--version']) ? 'blender' : null;
}

/**
 * Blender's bone heads for `requests` ([{clip, times, t0}]) on the file
 * `bytes`: `{ clips: { name: { frames: [{bone: [x, y, z]}] } } }` (glTF axes).
 */
function blenderHeads(blender, bytes, requests) {
  const dir = mkdtempSync(join(tmpdir(), 'bench-clips-'));
  const model = join(dir, 'clip.glb');
  const request = join(dir, 'request.json');
  const out = join(dir, 'heads.json');
  writeFileSync(model, bytes);
  writeFileSync(request, JSON.stringify(requests));
  const r = spawnSync(
    blender,
    ['-b', '--factory-startup', '-noaudio', '-P', BLENDER_SCRIPT, '--', model, request, out],
    { encoding: 'utf8', maxBuffer: 64 << 20 },
  );
  if (r.status !== 0) throw new StepError(`blender failed (${r.status}): ${(r.stderr || r.stdout).slice(-2000)}`);
  return JSON.parse(readFileSync(out, 'utf8'));
}

/** The largest distance (file units) between Blender's and three.js's heads of the bones both name. */
function headsApart(blender, three) {
  let worst = 0;
  let compared = 0;
  blender.forEach((frame, k) => {
    for (const [name, p] of Object.entries(frame)) {
      const q = three[k][name];
      if (!q) continue;
      worst = Math.max(worst, Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
      compared += 1;
    }
  });
  return { worst, compared };
}

/** The scale the importer's size check offers for `file` (1 when it offers none). */
function offeredScale(wasm, bytes, file) {
  const c = JSON.parse(wasm.importGltf(bytes, JSON.stringify({ name: 'figure', fileName: file })));
  return typeof c.suggestedScale === 'number' ? c.suggestedScale : 1;
}

const evenly = (duration, n) => Array.from({ length: n }, (_, i) => (duration * i) / (n - 1));
const round = (v, d) => (v === null ? null : Number(v.toFixed(d)));

runMain('bench:clips', async () => {
  const models = option('--models', MODEL_FILES.join(',')).split(',');
  const generations = count('--generations', 20);
  const population = count('--population', 30, 0);
  const offered = process.argv.includes('--offered-scale');
  const untilSolved = process.argv.includes('--until-solved');
  const blender = process.argv.includes('--no-blender') ? null : blenderCommand();
  if (blender) info(`Blender: ${probe(blender, ['--version'])?.split('\n')[0]}`);
  const wasm = await import(pathToFileURL(join(ROOT, 'web', 'src', 'wasm', 'pkg', 'creature_farm.js')).href);
  wasm.initSync({ module: readFileSync(join(ROOT, 'web', 'src', 'wasm', 'pkg', 'creature_farm_bg.wasm')) });
  const rows = [];
  const sweep = [];
  for (const file of models) {
    section(file);
    const original = readModel(file);
    const evolved = {};
    for (const kind of ['stand', 'walk']) {
      try {
        evolved[kind] = evolveImported(wasm, original, file, kind, {
          population,
          generations,
          seed: 1,
          scale: offered ? offeredScale(wasm, original, file) : 1,
          untilSolved,
        });
      } catch (err) {
        warn(`${file}: ${err instanceof Error ? err.message : String(err)}`);
      }
    }
    // The clips, each export adding to the file the last one wrote.
    const clips = [];
    let bytes = original;
    for (const [kind, choice] of [
      ['stand', { name: 'stand', loop: false, inPlace: false }],
      ['walk', { name: 'walk', loop: true, inPlace: false }],
      ['walk', { name: 'walk-in-place', loop: true, inPlace: true }],
    ]) {
      const run = evolved[kind];
      if (!run) continue;
      try {
        bytes = run.env.exportRigAnimation(bytes, 0, 1, 0.5, JSON.stringify(choice));
      } catch (err) {
        warn(`${file} ${choice.name}: ${err instanceof Error ? err.message : String(err)}`);
        continue;
      }
      const report = JSON.parse(run.env.exportReport());
      info(`${choice.name}: ${report.note}`);
      clips.push({ run, choice, report, bytes: bytes.length });
    }
    const validator = await validatorErrors(bytes);
    const gltf = await loadGlb(bytes);
    const joints = await skinJoints(gltf);
    const rest = jointWorlds(gltf, joints, null, [0])[0];
    const own = gltf.animations.find((a) => !clips.some((c) => c.choice.name === a.name)) ?? null;
    const scale = clips[0]?.run.creature.source.unit_scale ?? 1;

    // Blender's heads for every clip at once (one import of the file).
    const plan = [
      ...(own ? [{ clip: own, row: null }] : []),
      ...clips.map((c) => ({ clip: gltf.animations.find((a) => a.name === c.choice.name), row: c })),
    ];
    // Blender names an unnamed clip i "Anim_i" (three.js: "animation_i").
    const blenderName = (clip) => {
      const i = gltf.animations.indexOf(clip);
      return gltf.parser.json.animations[i]?.name || `Anim_${i}`;
    };
    const requests = plan.map(({ clip }) => {
      const t0 = Math.min(...clip.tracks.map((t) => t.times[0]));
      return { clip: blenderName(clip), t0, times: evenly(clip.duration, BLENDER_SAMPLES).map((t) => Math.max(t, t0)) };
    });
    let heads = null;
    if (blender) {
      try {
        heads = blenderHeads(blender, bytes, requests);
      } catch (err) {
        warn(err instanceof Error ? err.message : String(err));
      }
    }
    for (const [k, { clip, row }] of plan.entries()) {
      const times = requests[k].times;
      const three = jointWorlds(gltf, joints, clip, times);
      const b = heads?.clips?.[requests[k].clip];
      let blenderMm = null;
      if (b?.frames) {
        const apart = headsApart(b.frames, three);
        blenderMm = apart.worst * scale * 1000;
        info(`${clip.name}: Blender vs three.js ${blenderMm.toFixed(4)} mm over ${apart.compared} bone samples`);
      } else if (b?.error) warn(`${clip.name}: ${b.error}`);
      const lengthMm =
        boneLengthChange(
          gltf,
          joints,
          rest,
          jointWorlds(gltf, joints, clip, evenly(clip.duration, 201)),
          translatedNodes(gltf, clip.name),
        ) *
        scale *
        1000;
      const out = {
        model: file,
        clip: clip.name,
        loop: Boolean(row?.choice.loop),
        validator_errors: validator.count,
        bone_length_change_max: round(lengthMm, 6),
        three_vs_physics_deg: null,
        three_vs_physics_mm: null,
        blender_vs_three_mm: round(blenderMm, 4),
        loop_closure_deg: null,
        loop_closure_mm: null,
        frames: null,
        bytes: bytes.length,
      };
      if (row) {
        const { run, choice, report } = row;
        const parts = run.creature.parts.length;
        const root = rootPart(run.creature);
        const expected = shapedRecording(run.poses, parts, root, report.loop, choice.inPlace);
        // rigErrors samples frame f at f·dt: the clip runs at the physics rate here.
        const e = await rigErrors(gltf, expected, run.creature, run.dt, 1, clip.name);
        out.three_vs_physics_deg = round(e.deg, 4);
        out.three_vs_physics_mm = round(e.mm, 3);
        out.frames = report.frames;
        out.bytes = row.bytes;
        if (choice.loop) {
          const rootBone = await gltf.parser.getDependency('node', run.creature.parts[root].bone.node);
          const followed = await Promise.all(
            run.creature.parts.filter((p) => p.bone).map((p) => gltf.parser.getDependency('node', p.bone.node)),
          );
          const c = loopClosure(gltf, clip, rootBone, followed, scale);
          out.loop_closure_deg = round(c.deg, 3);
          out.loop_closure_mm = round(c.mm, 3);
        }
        info(
          `${clip.name}: three.js vs physics ${e.deg.toFixed(3)}° / ${e.mm.toFixed(2)} mm; bone length change ${lengthMm.toExponential(2)} mm${choice.loop ? `; loop closure ${out.loop_closure_deg}° / ${out.loop_closure_mm} mm` : ''}`,
        );
      }
      rows.push(out);
    }
    if (process.argv.includes('--absorb-sweep')) {
      for (const [kind, run] of Object.entries(evolved)) {
        const row = { model: file, champion: kind, errors: [] };
        for (const absorbDeg of [0, 0.25, 1, 3, 10]) {
          const glb = run.env.exportRigAnimation(original, 0, 1, 0.5, JSON.stringify({ absorbDeg, name: 'sweep' }));
          const e = await rigErrors(await loadGlb(glb), run.poses, run.creature, run.dt, 1, 'sweep');
          row.errors.push({ absorb_deg: absorbDeg, deg: round(e.deg, 3), mm: round(e.mm, 1) });
        }
        info(
          `${kind} absorbing turn → error: ${row.errors.map((e) => `${e.absorb_deg}°: ${e.deg}° / ${e.mm} mm`).join(', ')}`,
        );
        sweep.push(row);
      }
    }
    for (const run of Object.values(evolved)) run.env.free();
  }
  console.log(JSON.stringify(sweep.length ? { clips: rows, absorb: sweep } : { clips: rows }));
});
