//! Number parsing and formatting for people (ranges in messages, the text reports). Data output (CSV,
//! JSON samples) never goes through here: it prints every f64 in full round-trip precision.

/// `x` with `digits` significant digits, trailing zeros dropped; exponent form outside
/// 1e-4 ≤ |x| < 1e7. `inf` / `-inf` / `NaN` as Rust spells them.
pub fn sig(x: f64, digits: usize) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".to_string();
    }
    let digits = digits.max(1);
    let a = x.abs();
    if !(1.0e-4..1.0e7).contains(&a) {
        let s = format!("{:.*e}", digits - 1, x);
        return match s.split_once('e') {
            Some((m, e)) => format!("{}e{}", trim_zeros(m), e),
            None => s,
        };
    }
    let magnitude = a.log10().floor() as i32;
    let decimals = (digits as i32 - 1 - magnitude).max(0) as usize;
    let s = trim_zeros(&format!("{x:.decimals$}"));
    if s == "-0" {
        "0".to_string()
    } else {
        s
    }
}

/// A range bound as a person would write it: `1`, `0.05`, `1e-6`, `100000`, `68.7549`.
pub fn bound(x: f64) -> String {
    if x.is_infinite() {
        return if x > 0.0 {
            "∞".to_string()
        } else {
            "-∞".to_string()
        };
    }
    if x != 0.0 && x.abs() < 1.0e-3 {
        // Shortest exact form, e.g. 1e-6, 1e-14.
        return format!("{x:e}");
    }
    sig(x, 6)
}

/// `[min, max]`.
pub fn range(min: f64, max: f64) -> String {
    format!("[{}, {}]", bound(min), bound(max))
}

fn trim_zeros(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

/// A number as a person may type it: spaces around it ignored, and the minus sign U+2212 (as
/// this tool's own help and the page print "−0.3") read as `-`. Rust's `f64` syntax otherwise.
pub fn parse(text: &str) -> Result<f64, std::num::ParseFloatError> {
    let t = text.trim();
    match t.strip_prefix('\u{2212}') {
        Some(rest) => format!("-{rest}").parse(),
        None => t.parse(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits() {
        assert_eq!(sig(0.123456789, 6), "0.123457");
        assert_eq!(sig(162.0, 6), "162");
        assert_eq!(sig(-0.00012345678, 4), "-0.0001235");
        assert_eq!(sig(1.5e-7, 3), "1.5e-7");
        assert_eq!(sig(2.0e9, 3), "2e9");
        assert_eq!(sig(-0.0, 3), "0");
        assert_eq!(sig(f64::INFINITY, 3), "inf");
    }

    #[test]
    fn bounds() {
        assert_eq!(range(-1.0, 1.0), "[-1, 1]");
        assert_eq!(range(1.0e-6, 0.05), "[1e-6, 0.05]");
        assert_eq!(range(0.0, 1.0e5), "[0, 100000]");
        assert_eq!(bound(1.2 * 180.0 / std::f64::consts::PI), "68.7549");
        assert_eq!(bound(1.0e-14), "1e-14");
    }

    #[test]
    fn a_typographic_minus_reads_as_minus() {
        assert_eq!(parse(" −0.3 "), Ok(-0.3));
        assert_eq!(parse("-2"), Ok(-2.0));
        assert!(parse("0,3").is_err());
        assert!(parse("−").is_err());
    }
}
