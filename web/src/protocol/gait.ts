/**
 * The gait of a generation's champion, as the page's gait table shows it:
 * per foot (a part other than the root that touched the ground) its step
 * frequency and duty factor, and for the creature its mean speed, effort and
 * cost of transport (definitions in docs/tasks.md, "Effort and gait").
 *
 * The engine writes it in the run files' snake_case `champion.gait` shape
 * (`SimEnvironment.championGaitJson()`); `championGaitFromJson` reads that
 * strictly (unknown or missing keys are a bug on one side of the boundary)
 * and the worker posts the camelCase form below with `env/generation`.
 */
import { isCount, isFiniteNumber, isObject, isText } from './checks';

/** Most feet a gait may list (a creature's parts are bounded far below this). */
export const MAX_GAIT_FEET = 1024;

/** One foot's gait. */
export interface FootGait {
  /** Part name. */
  part: string;
  /** Touch-downs per second after the first one (Hz). */
  stepFrequencyHz: number;
  /** Fraction of the episode's frames in contact (0…1). */
  dutyFactor: number;
}

/** The gait of one champion's episode. */
export interface ChampionGait {
  /** The generation whose champion it is. */
  generation: number;
  feet: FootGait[];
  /** Largest step frequency over the feet (Hz). */
  stepFrequencyHz: number;
  /** Mean duty factor over the feet. */
  dutyFactor: number;
  /** Root's horizontal displacement start → end (m). */
  distanceM: number;
  /** `distanceM` over the episode's seconds (m/s). */
  meanSpeedMS: number;
  /** Σ |torque × joint angular velocity| × dt over the episode (J). */
  effortJ: number;
  /** effort / (mass × g × distance), dimensionless; null when the root barely moved. */
  costOfTransport: number | null;
}

const GAIT_KEYS = [
  'feet',
  'step_frequency_hz',
  'duty_factor',
  'distance_m',
  'mean_speed_m_s',
  'effort_j',
  'cost_of_transport',
] as const;
const FOOT_KEYS = ['part', 'step_frequency_hz', 'duty_factor'] as const;

function exactKeys(o: Record<string, unknown>, keys: readonly string[], path: string): void {
  for (const k of keys) if (!(k in o)) throw new Error(`champion gait: "${path}${k}" is missing`);
  for (const k of Object.keys(o))
    if (!keys.includes(k)) throw new Error(`champion gait: "${path}${k}" is not a field of the gait`);
}

function finite(o: Record<string, unknown>, key: string, path: string): number {
  const v = o[key];
  if (!isFiniteNumber(v))
    throw new Error(`champion gait: "${path}${key}" must be a finite number, got ${JSON.stringify(v)}`);
  return v;
}

/** Reads the engine's gait JSON of generation `generation`'s champion; throws an Error naming the first bad field. */
export function championGaitFromJson(text: string, generation: number): ChampionGait {
  const value: unknown = JSON.parse(text);
  if (!isObject(value)) throw new Error('champion gait: expected a JSON object');
  exactKeys(value, GAIT_KEYS, '');
  const rawFeet = value.feet;
  if (!Array.isArray(rawFeet) || rawFeet.length > MAX_GAIT_FEET)
    throw new Error(`champion gait: "feet" must be a list of at most ${MAX_GAIT_FEET}`);
  const feet = rawFeet.map((f: unknown, i: number): FootGait => {
    const path = `feet[${i}].`;
    if (!isObject(f)) throw new Error(`champion gait: "feet[${i}]" must be an object`);
    exactKeys(f, FOOT_KEYS, path);
    if (!isText(f.part, 200)) throw new Error(`champion gait: "${path}part" must be a name`);
    return {
      part: f.part,
      stepFrequencyHz: finite(f, 'step_frequency_hz', path),
      dutyFactor: finite(f, 'duty_factor', path),
    };
  });
  const cot = value.cost_of_transport;
  if (cot !== null && !isFiniteNumber(cot))
    throw new Error(`champion gait: "cost_of_transport" must be a finite number or null, got ${JSON.stringify(cot)}`);
  return {
    generation,
    feet,
    stepFrequencyHz: finite(value, 'step_frequency_hz', ''),
    dutyFactor: finite(value, 'duty_factor', ''),
    distanceM: finite(value, 'distance_m', ''),
    meanSpeedMS: finite(value, 'mean_speed_m_s', ''),
    effortJ: finite(value, 'effort_j', ''),
    costOfTransport: cot,
  };
}

function isFootGait(v: unknown): v is FootGait {
  return isObject(v) && isText(v.part, 200) && isFiniteNumber(v.stepFrequencyHz) && isFiniteNumber(v.dutyFactor);
}

/** Checks a posted gait (the camelCase form) field by field. */
export function isChampionGait(v: unknown): v is ChampionGait {
  return (
    isObject(v) &&
    isCount(v.generation) &&
    Array.isArray(v.feet) &&
    v.feet.length <= MAX_GAIT_FEET &&
    v.feet.every(isFootGait) &&
    isFiniteNumber(v.stepFrequencyHz) &&
    isFiniteNumber(v.dutyFactor) &&
    isFiniteNumber(v.distanceM) &&
    isFiniteNumber(v.meanSpeedMS) &&
    isFiniteNumber(v.effortJ) &&
    (v.costOfTransport === null || isFiniteNumber(v.costOfTransport))
  );
}
