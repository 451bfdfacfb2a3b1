/**
 * Colours shared by the 3D view and the charts, so a species has one colour
 * everywhere: hues spread by the golden angle from the species' stable id
 * (neighbouring ids get very different hues; an id keeps its colour for the
 * whole run). Pure functions, no DOM or three.js.
 */

/** The golden angle in degrees: successive ids land far apart on the hue wheel. */
const GOLDEN_ANGLE_DEG = 137.508;

/** Hue (degrees, 0–360) of a species. */
export function speciesHue(id: number): number {
  return (((id * GOLDEN_ANGLE_DEG + 28) % 360) + 360) % 360;
}

/** HSL → RGB, each channel 0–1. `h` in degrees, `s` and `l` 0–1. */
export function hslToRgb(h: number, s: number, l: number): [number, number, number] {
  const k = (n: number): number => (n + h / 30) % 12;
  const a = s * Math.min(l, 1 - l);
  const f = (n: number): number => l - a * Math.max(-1, Math.min(k(n) - 3, Math.min(9 - k(n), 1)));
  return [f(0), f(8), f(4)];
}

/** A species' colour as RGB 0–1 (for three.js instance colours). */
export function speciesRgb(id: number): [number, number, number] {
  return hslToRgb(speciesHue(id), 0.62, 0.56);
}

/** A species' colour as CSS text (for charts and legends). */
export function speciesCss(id: number, alpha = 1): string {
  const h = speciesHue(id).toFixed(1);
  return alpha >= 1 ? `hsl(${h} 62% 56%)` : `hsl(${h} 62% 56% / ${alpha})`;
}

/** Parses `#rrggbb` (part colours in creature files) into RGB 0–1; grey for anything else. */
export function parseHexColour(text: string): [number, number, number] {
  const m = /^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(text.trim());
  if (!m) return [0.6, 0.6, 0.6];
  return [parseInt(m[1] as string, 16) / 255, parseInt(m[2] as string, 16) / 255, parseInt(m[3] as string, 16) / 255];
}

/** `a` blended toward `b` by `t` (0 gives `a`). */
export function mixRgb(a: readonly [number, number, number], b: readonly [number, number, number], t: number): [number, number, number] {
  return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
}
