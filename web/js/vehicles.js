// The vehicle slots of compare mode: up to four cars under the same steering and speed, each with
// its own rear/front steer ratio Kl, colour and legend entry. A slot keeps its colour whatever Kl
// it is given, so the legend, the paths, the plot traces and the table columns always match.
//
// The colours are the page's own (style.css --veh-0 … --veh-3, read once here so that the canvas,
// the plots and the CSS swatches agree): the first three are the page's negative-phase, 2WS and
// positive-phase colours, the fourth an amber that stands apart from them on the dark ground.

import { fixed, signed } from './format.js';
import { cssVar } from './offscreen.js';

export const MAX_VEHICLES = 4;
export const DEFAULT_KLS = [-0.3, 0, 0.3];
export const FALLBACK_COLOURS = ['#ff4f8b', '#a7b3c2', '#2ec4f1', '#edae49'];

/** The slot colours from the CSS custom properties (with fallbacks). */
export function vehicleColours() {
  const style = getComputedStyle(document.documentElement);
  return FALLBACK_COLOURS.map((c, i) => cssVar(style, '--veh-' + i, c));
}

/** "Kl −0.30", "Kl 0 · 2WS", "Kl +0.30": the legend text of a ratio. */
export function klLabel(kl) {
  if (!Number.isFinite(kl)) return 'Kl —';
  if (Math.abs(kl) < 5e-10) return 'Kl 0 · 2WS';
  return 'Kl ' + signed(kl, 2);
}

/** Phase in words. */
export function phaseOf(kl) {
  if (!Number.isFinite(kl)) return '';
  if (kl < -1e-9) return 'negative (opposite) phase';
  if (kl > 1e-9) return 'positive (same) phase';
  return '2WS (front steer only)';
}

/** Short number text for URLs and files: at most 6 decimals, no float noise ("0.3", "-0.25"). */
export function numText(v) {
  return String(+Number(v).toFixed(6));
}

/**
 * The zero-sideslip ratio of the linear bicycle model at speed `u` (MODEL.md §8 d):
 * Kl0(u) = (−b + a M u²/(L C_r)) / (a + b M u²/(L C_f)), C_f = 2 C1f, C_r = 2 C1r.
 */
export function zeroSideslipKl(p, u) {
  const a = p.a_m, b = p.b_m, L = a + b;
  const M = p.mass_unsprung_kg + p.mass_sprung_kg;
  const Cf = 2 * p.c1_front_n_per_rad, Cr = 2 * p.c1_rear_n_per_rad;
  const k = (M * u * u) / L;
  return (-b + (a * k) / Cr) / (a + (b * k) / Cf);
}

/** Default Kl of the 4th car: the zero-sideslip ratio at the target speed, rounded, within [−1, 1]. */
export function fourthKl(p, speed) {
  const u = Number.isFinite(speed) && speed >= 5 ? speed : 20;
  const k = zeroSideslipKl(p, u);
  if (!Number.isFinite(k)) return 0.6;
  return Math.min(1, Math.max(-1, Math.round(k * 100) / 100));
}

export function fourthKlNote(p, speed) {
  const u = Number.isFinite(speed) && speed >= 5 ? speed : 20;
  return 'zero-sideslip ratio Kl0 at ' + fixed(u, 1) + ' m/s, at which the linear bicycle model turns without sideslip';
}
