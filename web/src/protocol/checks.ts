/**
 * The small run-time checks every channel's guards are built from:
 * `postMessage` data is untyped when it arrives, so each guard checks the
 * shape field by field with these.
 */

/** A non-null object (arrays included), so its fields can be read. */
export const isObject = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null;
export const isFiniteNumber = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);
/** Any number, NaN and infinities included (fitness may be either). */
export const isNumber = (v: unknown): v is number => typeof v === 'number';
export const isNumberArray = (v: unknown): v is number[] => Array.isArray(v) && v.every((x) => typeof x === 'number');
export const isInt = (v: unknown, min: number, max: number): v is number =>
  typeof v === 'number' && Number.isInteger(v) && v >= min && v <= max;
/** Ids, counts, generations and frame numbers: whole numbers JS holds exactly. */
export const isCount = (v: unknown): v is number => isInt(v, 0, Number.MAX_SAFE_INTEGER);
export const isText = (v: unknown, maxChars: number): v is string => typeof v === 'string' && v.length <= maxChars;
export const isModule = (v: unknown): v is WebAssembly.Module =>
  typeof WebAssembly !== 'undefined' && v instanceof WebAssembly.Module;
/** The `during`/`message`/`fatal` triple every `*error` message carries. */
export const isFailure = (v: Record<string, unknown>): boolean =>
  typeof v.during === 'string' && typeof v.message === 'string' && typeof v.fatal === 'boolean';
