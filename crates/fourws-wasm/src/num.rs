//! Numbers as text, exactly as Rust's `{}` (Display) and `{:?}` (Debug) write an f64, but with
//! the shortest round-trip digits taken from JS (`Number.prototype.toString`) instead of the
//! core formatter's float code (Grisu with a Dragon4 fallback and its bignums): that code was a
//! seventh of the release wasm. Both sides produce the shortest digit string that reads back to
//! the same f64, the closest one to it when several are that short; only the layout (where the
//! point goes, when an exponent is used) is Rust's, rebuilt here. The wasm tests compare both
//! functions with Rust's own formatter on special values and random bit patterns.

use core::fmt;
use fourws_core::{Error, Sample};
use js_sys::{Array, Number};
use wasm_bindgen::JsValue;

/// Displays an f64 as Rust's `{}` does.
#[derive(Clone, Copy)]
pub(crate) struct Disp(pub f64);


impl fmt::Display for Disp {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&display(self.0))
    }
}


/// The message of a core error, numbers as the core's `MessageNum` writes them (so the text is
/// the CLI's).
pub(crate) fn error_text(e: &Error) -> String {
    let mut s = String::new();
    let _ = e.write_message(&mut s, MessageNum);
    s
}

/// Displays an f64 as `fourws_core::error::MessageNum` does.
struct MessageNum(f64);

impl fmt::Display for MessageNum {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&if fourws_core::error::message_uses_exponent(self.0) { debug(self.0) } else { display(self.0) })
    }
}

/// Rust's `{}` of `x`.
pub fn display(x: f64) -> String {
    format_with(x, js_text(x).as_bytes(), false)
}

/// Rust's `{:?}` of `x`.
pub fn debug(x: f64) -> String {
    format_with(x, js_text(x).as_bytes(), true)
}

/// One CSV line of `s` (with `\n`), as `fourws_core::csv::write_row` writes it: one call into
/// JS for the whole row.
pub(crate) fn csv_row(out: &mut String, s: &Sample) {
    let values = Array::new();
    for x in s {
        values.push(&JsValue::from_f64(*x));
    }
    let joined: String = values.join(",").into();
    for (i, (x, text)) in s.iter().zip(joined.as_bytes().split(|b| *b == b',')).enumerate() {
        if i > 0 {
            out.push(',');
        }
        out.push_str(&format_with(*x, text, true));
    }
    out.push('\n');
}

fn js_text(x: f64) -> String {
    Number::to_string_with_radix(&Number::from(x), 10).map(String::from).unwrap_or_else(|_| "NaN".to_string())
}

/// Lays out `x` as Rust does, from JS's text of it (`1.25`, `1e-7`, `1.5e+21`, `-0.001`).
/// Bytes only, no slicing that could panic (a panic message would pull in the formatter's
/// Unicode tables).
fn format_with(x: f64, js: &[u8], debug: bool) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    let mut out = String::with_capacity(24);
    if x.is_sign_negative() {
        out.push('-');
    }
    if x.is_infinite() {
        out.push_str("inf");
        return out;
    }
    // Digits d1 d2 … dn (d1 ≠ 0, no trailing zeros) and e with |x| = 0.d1…dn × 10^e.
    let mut digits: Vec<u8> = Vec::with_capacity(20);
    let mut point: Option<i32> = None;
    let mut exp: i32 = 0;
    let mut exp_neg = false;
    let mut in_exp = false;
    for &b in js {
        match b {
            b'0'..=b'9' if in_exp => exp = exp.saturating_mul(10).saturating_add((b - b'0') as i32),
            b'0'..=b'9' => digits.push(b),
            b'.' => point = Some(digits.len() as i32),
            b'e' | b'E' => in_exp = true,
            b'-' if in_exp => exp_neg = true,
            _ => {}
        }
    }
    if exp_neg {
        exp = -exp;
    }
    let point = point.unwrap_or(digits.len() as i32);
    let lead = digits.iter().take_while(|d| **d == b'0').count();
    digits.drain(..lead);
    while digits.last() == Some(&b'0') {
        digits.pop();
    }
    if x == 0.0 || digits.is_empty() {
        out.push_str(if debug { "0.0" } else { "0" });
        return out;
    }
    let mut e = point + exp - lead as i32;
    // Both sides pick the closest shortest string; at an exact tie between two of them JS takes
    // the even one, Rust's Dragon4 the upper: take the upper too.
    if tie_above(x.abs(), &digits, e) {
        e += round_up(&mut digits);
    }
    let n = digits.len() as i32;
    let abs = x.abs();
    let push = |out: &mut String, d: &[u8]| out.extend(d.iter().map(|b| *b as char));
    let (head, tail) = digits.split_at(e.clamp(0, n) as usize);
    if debug && !(1e-4..1e16).contains(&abs) {
        // d1[.d2…dn]e(e−1)
        let (first, rest) = digits.split_at(1);
        push(&mut out, first);
        if !rest.is_empty() {
            out.push('.');
            push(&mut out, rest);
        }
        out.push('e');
        push_int(&mut out, e - 1);
    } else if e <= 0 {
        out.push_str("0.");
        out.extend(core::iter::repeat_n('0', (-e) as usize));
        push(&mut out, &digits);
    } else if e < n {
        push(&mut out, head);
        out.push('.');
        push(&mut out, tail);
    } else {
        push(&mut out, &digits);
        out.extend(core::iter::repeat_n('0', (e - n) as usize));
        if debug {
            out.push_str(".0");
        }
    }
    out
}

/// Whether `x` (> 0, finite) lies exactly halfway between the decimal 0.d1…dn × 10^e and the next
/// n-digit decimal above it: 2x = (2D + 1)·10^k with D = d1…dn, k = e − n. Exact integer
/// arithmetic on x = M·2^E; a tie needs (2D + 1)·5^|k| to fit in the 53 bits of M (times a
/// power of two), so |k| ≤ 24 and u128 suffices.
fn tie_above(x: f64, digits: &[u8], e: i32) -> bool {
    let n = digits.len() as i32;
    if n > 18 {
        return false;
    }
    let d = digits.iter().fold(0u128, |a, b| a * 10 + (b - b'0') as u128);
    let t = 2 * d + 1;
    let bits = x.to_bits();
    let exp_bits = ((bits >> 52) & 0x7ff) as i32;
    let frac = (bits & ((1u64 << 52) - 1)) as u128;
    let (m, be) = if exp_bits == 0 { (frac, -1074) } else { (frac | (1u128 << 52), exp_bits - 1075) };
    let k = e - n;
    if k.abs() > 24 {
        return false;
    }
    let pow5 = 5u128.pow(k.unsigned_abs());
    // a·2^s == b, with a, b < 2^128 and no overflow.
    let eq_shifted = |a: u128, s: i32, b: u128| -> bool {
        if s >= 0 {
            (s as u32) < a.leading_zeros() && a << s == b
        } else {
            ((-s) as u32) < b.leading_zeros() && b << (-s) == a
        }
    };
    if k >= 0 {
        // M·2^(E+1) = (2D+1)·5^k·2^k
        eq_shifted(m, be + 1 - k, t * pow5)
    } else {
        // M·5^j·2^(E+1+j) = 2D+1, j = −k
        eq_shifted(m * pow5, be + 1 - k, t)
    }
}

/// Adds one unit in the last place of the digit string; returns 1 if it gained a digit (999 → 1).
fn round_up(digits: &mut Vec<u8>) -> i32 {
    for d in digits.iter_mut().rev() {
        if *d == b'9' {
            *d = b'0';
        } else {
            *d += 1;
            while digits.last() == Some(&b'0') {
                digits.pop();
            }
            return 0;
        }
    }
    digits.clear();
    digits.push(b'1');
    1
}

fn push_int(out: &mut String, v: i32) {
    if v < 0 {
        out.push('-');
    }
    let mut buf = [0u8; 12];
    let mut i = buf.len();
    let mut u = v.unsigned_abs();
    loop {
        i -= 1;
        buf[i] = b'0' + (u % 10) as u8;
        u /= 10;
        if u == 0 {
            break;
        }
    }
    out.extend(buf.iter().skip(i).map(|b| *b as char));
}
