//! Number formats of the screen (and of the headless report): three significant digits
//! everywhere, spreads printed to the value's precision, slopes in five characters, text cut to a
//! width.

/// Decimal places that give `x` three significant digits in fixed notation, or `None`
/// when `x` is shown in exponent notation (outside 1e-3 ≤ |x| < 1e5) or is not finite.
fn decimals(x: f64) -> Option<usize> {
    let a = x.abs();
    if !x.is_finite() || (a != 0.0 && !(1e-3..1e5).contains(&a)) {
        return None;
    }
    if a == 0.0 || a >= 100.0 {
        return Some(0);
    }
    // Digits before the first significant one after the point, plus three.
    let e = a.log10().floor() as i32; // −3 ≤ e ≤ 1
    Some((2 - e).max(0) as usize)
}

/// `x` with three significant digits: fixed notation within 1e-3–1e5 (`0.00134`,
/// `12.5`, `1200`), exponent notation outside (`3.00e-5`); "–" when not finite.
pub fn sig(x: f64) -> String {
    if !x.is_finite() {
        return "–".into();
    }
    if x == 0.0 {
        return "0".into();
    }
    // Rounding can carry into the next decade (9.996 → 10.0): format, then check.
    match decimals(x) {
        Some(d) => {
            let s = format!("{x:.d$}");
            let r: f64 = s.parse().unwrap_or(x);
            match decimals(r) {
                Some(d2) if d2 < d => format!("{r:.d2$}"),
                _ => s,
            }
        }
        None => format!("{x:.2e}"),
    }
}

/// `value±spread`, the spread to the value's precision (`1200±24`, `0.0410±0.0012`);
/// a spread that is zero (or rounds to zero there) is left out, as is a missing one.
pub fn pm(value: f64, spread: Option<f64>) -> String {
    let v = sig(value);
    let Some(s) = spread.filter(|s| s.is_finite() && *s > 0.0) else {
        return v;
    };
    if value == 0.0 {
        return format!("0±{}", sig(s));
    }
    match decimals(value) {
        Some(d) => {
            let st = format!("{s:.d$}");
            if st.parse::<f64>().is_ok_and(|x| x == 0.0) {
                v
            } else {
                format!("{v}±{st}")
            }
        }
        None => format!("{v}±{s:.1e}"),
    }
}

/// `text` cut to `width` characters, with "…" marking a cut.
pub fn fit(text: &str, width: usize) -> String {
    if text.chars().count() <= width {
        return text.to_string();
    }
    let mut s: String = text.chars().take(width.saturating_sub(1)).collect();
    s.push('…');
    s
}

/// A slope as the controls column shows it: `+0.85`, `−1.2`, `+12`, at most 5 characters.
pub fn slope(v: f64) -> String {
    if !v.is_finite() {
        return "  n/a".into();
    }
    let t = if v.abs() < 9.995 {
        format!("{:+.2}", v)
    } else if v.abs() < 99.5 {
        format!("{:+.1}", v)
    } else {
        format!("{:+.0}", v)
    };
    let t = if t.chars().count() > 5 {
        format!("{:+.0e}", v)
    } else {
        t
    };
    t.replace('-', "−")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn three_significant_digits_at_every_magnitude() {
        assert_eq!(sig(0.003), "0.00300");
        assert_eq!(sig(1.34e-3), "0.00134");
        assert_eq!(sig(0.0412), "0.0412");
        assert_eq!(sig(0.121), "0.121");
        assert_eq!(sig(5.4), "5.40");
        assert_eq!(sig(12.46), "12.5");
        assert_eq!(sig(1200.0), "1200");
        assert_eq!(sig(3e-5), "3.00e-5");
        assert_eq!(sig(9.9996), "10.0");
        assert_eq!(sig(0.0), "0");
        assert_eq!(sig(f64::NAN), "–");
    }

    #[test]
    fn spreads_follow_the_values_precision() {
        assert_eq!(pm(1200.0, Some(24.0)), "1200±24");
        assert_eq!(pm(0.0041, Some(5.86e-4)), "0.00410±0.00059");
        assert_eq!(pm(0.121, Some(0.0123)), "0.121±0.012");
        assert_eq!(pm(0.0, Some(0.0)), "0");
        assert_eq!(pm(5.4, None), "5.40");
        assert_eq!(pm(3e-5, Some(2e-6)), "3.00e-5±2.0e-6");
    }

    #[test]
    fn slopes_fit_five_characters() {
        assert_eq!(slope(0.853), "+0.85");
        assert_eq!(slope(-1.234), "−1.23");
        assert_eq!(slope(12.34), "+12.3");
        assert_eq!(slope(-123.4), "−123");
        assert!(slope(1.0e7).chars().count() <= 5, "{}", slope(1.0e7));
        assert_eq!(slope(f64::NAN), "  n/a");
    }
}
