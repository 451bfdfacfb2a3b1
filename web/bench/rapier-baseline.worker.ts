/**
 * The browser benchmark's baseline: the quad bot built the way most browser
 * projects do it, with `@dimforge/rapier3d-compat` (Rapier's official JS
 * bindings) stepped from JavaScript in a worker and the NEAT network
 * activated in JavaScript every frame. Same bodies, shapes, densities,
 * frictions, hinge limits, force-based PD motors, self-collision rule,
 * ground, time step and solver iterations as sim-wasm builds from the same
 * creature file; the paper's output mapping (target angle and velocity per
 * axis); fitness `body.y × time` as the task's evaluator. Only the bench
 * page (web/bench/index.html) loads it.
 *
 * Messages: `BaselineRequest` in, `BaselineResult` out (baseline-types.ts).
 * The genomes come from the engine's NEAT (untimed), so the networks are of
 * the same kind as the playground's.
 */
import RAPIER from '@dimforge/rapier3d-compat';
import init, { NeatPopulation } from '../src/wasm/pkg/creature_farm.js';
import type { BaselineRequest, BaselineResult } from './baseline-types';
import { buildBodyPlan, hingeMapping, restPlacement, type BodyPlan } from './body-plan';
import { JsNetwork } from './js-network';

declare const self: DedicatedWorkerGlobalScope;

/** Collision groups as sim-wasm's: world = bit 0, creature parts = bit 1 (membership << 16 | filter). */
const WORLD_GROUPS = (0x0001 << 16) | 0xffff;
const groups = (self_: boolean): number => (0x0002 << 16) | (self_ ? 0x0003 : 0x0001);
/** Ground box half extents (m), as sim-wasm's world. */
const GROUND_HALF_M = 4000;
const GROUND_HALF_THICKNESS_M = 1;

type Request = BaselineRequest;

interface Built {
  world: RAPIER.World;
  bodies: RAPIER.RigidBody[];
  joints: RAPIER.RevoluteImpulseJoint[];
  maps: Array<ReturnType<typeof hingeMapping>>;
}

function build(plan: BodyPlan, req: Request): Built {
  const world = new RAPIER.World({ x: 0, y: -req.gravity, z: 0 });
  world.timestep = req.dtSeconds;
  world.numSolverIterations = req.solverIterations;
  world.numInternalPgsIterations = req.pgsIterations;
  world.createCollider(
    RAPIER.ColliderDesc.cuboid(GROUND_HALF_M, GROUND_HALF_THICKNESS_M, GROUND_HALF_M)
      .setTranslation(0, -GROUND_HALF_THICKNESS_M, 0)
      .setFriction(1)
      .setRestitution(0)
      .setCollisionGroups(WORLD_GROUPS),
  );
  const poses = restPlacement(plan, 0, 0, 0);
  const bodies = plan.parts.map((part, i) => {
    const pose = poses[i];
    if (!pose) throw new Error('missing pose');
    const body = world.createRigidBody(
      RAPIER.RigidBodyDesc.dynamic()
        .setTranslation(pose.p[0], pose.p[1], pose.p[2])
        .setRotation({ x: pose.q[0], y: pose.q[1], z: pose.q[2], w: pose.q[3] })
        .setCanSleep(false)
        .setCcdEnabled(false),
    );
    const s = part.shape;
    const desc =
      s.kind === 'box'
        ? RAPIER.ColliderDesc.cuboid(s.half[0], s.half[1], s.half[2])
        : s.kind === 'capsule'
          ? RAPIER.ColliderDesc.capsule(s.halfHeight, s.radius)
          : RAPIER.ColliderDesc.ball(s.radius);
    world.createCollider(
      desc
        .setDensity(part.density)
        .setFriction(part.friction)
        .setRestitution(0)
        .setCollisionGroups(groups(plan.selfCollision)),
      body,
    );
    return body;
  });
  const joints: RAPIER.RevoluteImpulseJoint[] = [];
  const maps: Array<ReturnType<typeof hingeMapping>> = [];
  for (const j of plan.order) {
    const jp = plan.joints[j];
    if (!jp) continue;
    if (!jp.hinge)
      throw new Error(`joint ${jp.name}: the baseline builds hinges only (the quad bot has no ball joints)`);
    const m = hingeMapping(jp);
    const a1 = jp.frame1.p;
    const a2 = jp.frame2.p;
    const data = RAPIER.JointData.revoluteWithAxes(
      { x: a1[0], y: a1[1], z: a1[2] },
      { x: a2[0], y: a2[1], z: a2[2] },
      { x: m.axis1[0], y: m.axis1[1], z: m.axis1[2] },
      { x: m.axis2[0], y: m.axis2[1], z: m.axis2[2] },
    );
    const joint = world.createImpulseJoint(
      data,
      bodies[jp.parent] as RAPIER.RigidBody,
      bodies[jp.child] as RAPIER.RigidBody,
      true,
    ) as RAPIER.RevoluteImpulseJoint;
    joint.setContactsEnabled(false);
    const [lo, hi] = jp.limits[0];
    const l1 = m.offset + m.sign * lo;
    const l2 = m.offset + m.sign * hi;
    joint.setLimits(Math.min(l1, l2), Math.max(l1, l2));
    joint.configureMotorModel(RAPIER.MotorModel.ForceBased);
    joint.configureMotor(m.offset + m.sign * jp.rest[0], 0, jp.stiffness, jp.damping);
    joint.setMotorMaxForce(jp.maxTorque);
    joints[j] = joint;
    maps[j] = m;
  }
  return { world, bodies, joints, maps };
}

/** One episode: walk input 1, network each frame, paper mapping, fitness += part.y × time. */
function episode(plan: BodyPlan, req: Request, genomeJson: string): { fitness: number; steps: number } {
  const b = build(plan, req);
  const net = new JsNetwork(genomeJson);
  const inputs = [1];
  const outputs = new Float64Array(net.outputCount);
  let fitness = 0;
  const unit = (o: number | undefined): number =>
    o === undefined || Number.isNaN(o) ? 0.5 : Math.min(1, Math.max(0, o));
  for (let frame = 1; frame <= req.frames; frame += 1) {
    net.activate(inputs, outputs);
    for (let j = 0; j < plan.joints.length; j += 1) {
      const jp = plan.joints[j];
      const joint = b.joints[j];
      const m = b.maps[j];
      if (!jp || !joint || !m) continue;
      const a = unit(outputs[6 * j]);
      const v = unit(outputs[6 * j + 3]);
      const [lo, hi] = jp.limits[0];
      joint.configureMotor(
        m.offset + m.sign * (lo + a * (hi - lo)),
        m.sign * (2 * v - 1) * jp.maxSpeed,
        jp.stiffness,
        jp.damping,
      );
    }
    b.world.step();
    // Read every part back, as a JS project does to score and draw its creatures.
    let y = 0;
    for (let i = 0; i < b.bodies.length; i += 1) {
      const t = (b.bodies[i] as RAPIER.RigidBody).translation();
      if (i === req.fitnessPart) y = t.y;
    }
    fitness += y * frame * req.dtSeconds;
  }
  b.world.free();
  return { fitness, steps: req.frames };
}

/** How far the parts drift in 1 s with motors holding the rest pose (m): near 0 when the joints map right. */
function settleError(plan: BodyPlan, req: Request): number {
  const b = build(plan, req);
  const start = b.bodies.map((body) => body.translation());
  const frames = Math.round(1 / req.dtSeconds);
  for (let f = 0; f < frames; f += 1) b.world.step();
  let worst = 0;
  b.bodies.forEach((body, i) => {
    const t = body.translation();
    const s = start[i] as { x: number; y: number; z: number };
    // Horizontal drift only: the creature may settle down onto the ground.
    worst = Math.max(worst, Math.hypot(t.x - s.x, t.z - s.z));
  });
  b.world.free();
  return worst;
}

/** The generation's genomes as JSON, from the engine's NEAT (not timed). */
async function genomes(req: Request): Promise<string[]> {
  await init();
  const pop = new NeatPopulation(req.neatConfigJson, req.inputs, req.outputs, req.seed);
  const out: string[] = [];
  for (let i = 0; i < pop.size(); i += 1) out.push(pop.genomeJson(i));
  pop.free();
  return out;
}

function reply(msg: BaselineResult): void {
  self.postMessage(msg);
}

self.onmessage = async (event: MessageEvent<Request>) => {
  try {
    const req = event.data;
    await RAPIER.init();
    const list = await genomes(req);
    const plan = buildBodyPlan(req.creatureJson);
    const settle = settleError(plan, req);
    const t0 = performance.now();
    let steps = 0;
    const fitness: number[] = [];
    for (const g of list) {
      const r = episode(plan, req, g);
      steps += r.steps;
      fitness.push(r.fitness);
    }
    reply({ ok: true, steps, ms: performance.now() - t0, fitness, settleError: settle, version: RAPIER.version() });
  } catch (err) {
    reply({ ok: false, message: err instanceof Error ? err.message : String(err) });
  }
};
