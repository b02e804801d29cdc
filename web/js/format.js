// Number formatting for the page: a true minus sign, a fixed number of decimals, and "—" for
// anything non-finite, so that NaN never reaches the screen.

export const DASH = '—';
export const MINUS = '−';
export const DEG_PER_RAD = 180 / Math.PI;
export const G = 9.80665; // standard gravity, for showing accelerations in g

/** `v` with `digits` decimals, a real minus sign, "—" when not finite. */
export function fixed(v, digits) {
  if (!Number.isFinite(v)) return DASH;
  // Avoid "−0.0": round first, then take the sign of the rounded value.
  const s = Math.abs(v).toFixed(digits);
  const isZero = Number(s) === 0;
  return (v < 0 && !isZero ? MINUS : '') + s;
}

/** Like `fixed`, with an explicit "+" for positive values (for signed quantities). */
export function signed(v, digits) {
  if (!Number.isFinite(v)) return DASH;
  const s = fixed(v, digits);
  return v > 0 && Number(Math.abs(v).toFixed(digits)) !== 0 ? '+' + s : s;
}

/** Side word for a signed quantity in the right-positive convention. */
export function side(v, epsilon, right, left, neither) {
  if (!Number.isFinite(v)) return '';
  if (v > epsilon) return right;
  if (v < -epsilon) return left;
  return neither;
}

/** Signed, with fewer decimals as the magnitude grows (fits a narrow readout): 2, 1 or 0. */
export function signedAdaptive(v, digits = 2) {
  if (!Number.isFinite(v)) return DASH;
  const a = Math.abs(v);
  const d = a >= 100 ? 0 : a >= 10 ? Math.max(0, digits - 1) : digits;
  return signed(v, d);
}
