/**
 * Hostile share-link payloads for the browser tests, made in Node: a real
 * link from the WASM build (a quadbot-stand champion after one generation,
 * built-in files), then that link broken each way issue 9 names. The record
 * layout is share_link.rs's (magic `CFSL`, varint version, task and creature
 * references, evaluator…); compression is raw DEFLATE (`node:zlib`).
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { deflateRawSync, inflateRawSync } from 'node:zlib';
import init, { SimEnvironment } from '../web/src/wasm/pkg/creature_farm.js';

const file = (name: string): string =>
  readFileSync(fileURLToPath(new URL(`../web/public/creatures/${name}`, import.meta.url)), 'utf8');
const b64 = (bytes: Uint8Array): string => Buffer.from(bytes).toString('base64url');
const pack = (record: Uint8Array): string => b64(deflateRawSync(record));

function varint(n: number): number[] {
  const out: number[] = [];
  do {
    let b = n & 0x7f;
    n = Math.floor(n / 128);
    if (n > 0) b |= 0x80;
    out.push(b);
  } while (n > 0);
  return out;
}
const str = (s: string): number[] => [...varint(Buffer.byteLength(s)), ...Buffer.from(s)];
/** A built-in file reference: kind 0, name, 64-bit content hash (0 here: not checked before the genome). */
const builtinRef = (name: string): number[] => [0, ...str(name), 0, 0, 0, 0, 0, 0, 0, 0];

/** Bytes of the record's magic, version and the two built-in references of a quadbot-stand link. */
function prefixLength(): number {
  return 4 + 1 + builtinRef('quadbot-stand').length + builtinRef('quadbot').length;
}

export interface HostileLink {
  what: string;
  payload: string;
  /** What the page's message must say. */
  message: RegExp;
}

/** A valid link payload and the hostile variants. */
export async function hostileLinks(): Promise<{ valid: string; hostile: HostileLink[] }> {
  await init({
    module_or_path: readFileSync(fileURLToPath(new URL('../web/src/wasm/pkg/creature_farm_bg.wasm', import.meta.url))),
  });
  const taskJson = file('quadbot-stand.task.json');
  const creatureJson = file('quadbot.creature.json');
  const env = new SimEnvironment(taskJson, creatureJson, 1, '{"population_size": 4}');
  env.beginGeneration();
  const batch = env.evaluateRange(0, env.populationSize());
  env.advance(batch.fitness, batch.flags, batch.fitness.length * env.frames());
  batch.free();
  const valid = env.shareLink(taskJson, creatureJson, 'quadbot-stand', 'quadbot');
  env.free();

  const record = new Uint8Array(inflateRawSync(Buffer.from(valid, 'base64url')));
  const rest = record.slice(prefixLength());
  const header = [...Buffer.from('CFSL'), 1];
  const wrongVersion = record.slice();
  wrongVersion[4] = 7;
  const otherTask = new Uint8Array([...header, ...builtinRef('humanoid-arm'), ...builtinRef('humanoid'), ...rest]);
  // Evaluator present, 33 KiB long (the limit is 32 KiB); the rest is never reached.
  const longEvaluator = new Uint8Array([
    ...header,
    ...builtinRef('quadbot-stand'),
    ...builtinRef('quadbot'),
    1,
    ...str('x'.repeat(33 * 1024)),
    ...rest.slice(1),
  ]);
  return {
    valid,
    hostile: [
      { what: 'invalid base64', payload: 'not*base64', message: /not base64url/ },
      // Cut at a whole number of base64 quads, so the base64 is fine and the DEFLATE data ends early.
      { what: 'truncated', payload: valid.slice(0, Math.floor(valid.length / 8) * 4), message: /truncated/ },
      { what: 'wrong version', payload: pack(wrongVersion), message: /version 7 is not supported/ },
      {
        what: 'genome not fitting the task',
        payload: pack(otherTask),
        message: /inputs and \d+ outputs but task 'humanoid-arm' needs/,
      },
      {
        what: 'evaluator over the length limit',
        payload: pack(longEvaluator),
        message: /evaluator\.source .*exceeds the limit/,
      },
      {
        what: 'decompression bomb',
        payload: pack(new Uint8Array(8 << 20)),
        message: /inflates to more than 1048576 bytes/,
      },
    ],
  };
}
