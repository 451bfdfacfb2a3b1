/**
 * How numbers are shown on the page: fixed decimals where the eye compares
 * values over time (fitness), compact forms for rates and counts. Kept in
 * one place so every panel formats the same way.
 */

/** Fitness with 4 decimals (XOR's scale is 0–4); "–" when unknown. */
export function formatFitness(value: number | null | undefined): string {
  if (value === null || value === undefined || !Number.isFinite(value)) return '–';
  return value.toFixed(4);
}

/** A count with thin-space thousands separators, e.g. 12 345. */
export function formatCount(value: number | null | undefined): string {
  if (value === null || value === undefined || !Number.isFinite(value)) return '–';
  const sign = value < 0 ? '-' : '';
  const digits = Math.round(Math.abs(value)).toString();
  return sign + digits.replace(/\B(?=(\d{3})+(?!\d))/g, '\u2009');
}

/** A rate per second: 3 significant digits below 100, whole numbers above. */
export function formatRate(perSecond: number | null | undefined, unit: string): string {
  if (perSecond === null || perSecond === undefined || !Number.isFinite(perSecond) || perSecond < 0) return '–';
  const shown = perSecond >= 100 ? formatCount(perSecond) : perSecond.toPrecision(3);
  return `${shown} ${unit}/s`;
}

/** A network output with 3 decimals, for the truth table. */
export function formatOutput(value: number | undefined): string {
  if (value === undefined || !Number.isFinite(value)) return '–';
  return value.toFixed(3);
}

/** A duration in ms as "850 ms", "12.3 s" or "4 min 05 s". */
export function formatDuration(ms: number): string {
  if (!Number.isFinite(ms) || ms < 0) return '–';
  if (ms < 1000) return `${Math.round(ms)} ms`;
  if (ms < 60_000) return `${(ms / 1000).toFixed(1)} s`;
  const totalSeconds = Math.round(ms / 1000);
  const minutes = Math.floor(totalSeconds / 60);
  const seconds = totalSeconds % 60;
  return `${minutes} min ${seconds.toString().padStart(2, '0')} s`;
}
