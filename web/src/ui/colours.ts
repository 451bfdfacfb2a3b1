/**
 * Colours shared by the 3D view and the charts, so a species has one colour
 * everywhere: hues spread by the golden angle from the species' stable id
 * (neighbouring ids get very different hues; an id keeps its colour for the
 * whole run). The conversions are three.js's `Color`, asked for the
 * channels as written (`NoColorSpace`: no colour management), so they are
 * the sRGB 0–1 values the 3D view blends and hands to three.js as sRGB.
 */
import { Color, NoColorSpace } from 'three';

/** The golden angle in degrees: successive ids land far apart on the hue wheel. */
const GOLDEN_ANGLE_DEG = 137.508;
/** Saturation and lightness of every species colour (0–1, and as CSS text). */
const SPECIES_S = 0.62;
const SPECIES_L = 0.56;
const SPECIES_SL_CSS = '62% 56%';
/** Part colours that are not `#rrggbb`. */
const FALLBACK_GREY: [number, number, number] = [0.6, 0.6, 0.6];

const scratch = new Color();

/** A colour's channels as written, 0–1. */
function channels(c: Color): [number, number, number] {
  return [c.r, c.g, c.b];
}

/** Hue (degrees, 0–360) of a species. */
export function speciesHue(id: number): number {
  return (((id * GOLDEN_ANGLE_DEG + 28) % 360) + 360) % 360;
}

/** A species' colour as sRGB 0–1 (for three.js instance colours). */
export function speciesRgb(id: number): [number, number, number] {
  return channels(scratch.setHSL(speciesHue(id) / 360, SPECIES_S, SPECIES_L, NoColorSpace));
}

/** A species' colour as CSS text (for charts and legends). */
export function speciesCss(id: number, alpha = 1): string {
  const h = speciesHue(id).toFixed(1);
  return alpha >= 1 ? `hsl(${h} ${SPECIES_SL_CSS})` : `hsl(${h} ${SPECIES_SL_CSS} / ${alpha})`;
}

/** Parses `#rrggbb` (part colours in creature files) into sRGB 0–1; grey for anything else. */
export function parseHexColour(text: string): [number, number, number] {
  const t = text.trim();
  if (!/^#[0-9a-f]{6}$/i.test(t)) return [...FALLBACK_GREY];
  return channels(scratch.setHex(parseInt(t.slice(1), 16), NoColorSpace));
}

/** `a` blended toward `b` by `t` (0 gives `a`), channel by channel in sRGB as the view always drew them. */
export function mixRgb(
  a: readonly [number, number, number],
  b: readonly [number, number, number],
  t: number,
): [number, number, number] {
  return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
}
