//! The only number formatters: every number a report shows passes through here, so the same value is
//! always written the same way and NaN or infinity never reaches a report.

/// Fixed decimals; "—" for a non-finite value; no "-0.0".
pub fn fixed(x: f64, decimals: usize) -> String {
    if !x.is_finite() {
        return "—".into();
    }
    let s = format!("{x:.decimals$}");
    if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// `sig` significant figures, switching to scientific notation outside 1e-3…1e6.
pub fn sig(x: f64, sig: usize) -> String {
    if !x.is_finite() {
        return "—".into();
    }
    if x == 0.0 {
        return "0".into();
    }
    let mag = x.abs().log10().floor() as i32;
    if !(-3..6).contains(&mag) {
        let s = format!("{:.*e}", sig.saturating_sub(1), x);
        // 1.250e7 → 1.25×10⁷ is nicer to read but harder to copy; keep e-notation, trimmed.
        return match s.split_once('e') {
            Some((m, e)) => format!("{}e{}", trim_zeros(m), e),
            None => s,
        };
    }
    let decimals = (sig as i32 - 1 - mag).max(0) as usize;
    fixed(x, decimals)
}

/// Up to `sig` significant figures with trailing zeros dropped: 3, 90, 0.432, 1.25e7.
pub fn short(x: f64) -> String {
    let s = sig(x, 6);
    if s.contains('e') {
        return s;
    }
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A value read from a file, for an error message: [`short`], or in words where it is not finite
/// ("not a number", "infinite", "minus infinite"), so a message never shows NaN.
pub fn told(x: f64) -> String {
    if x.is_nan() {
        "not a number".into()
    } else if x.is_infinite() {
        if x > 0.0 { "infinite" } else { "minus infinite" }.into()
    } else {
        short(x)
    }
}

fn trim_zeros(m: &str) -> &str {
    if m.contains('.') {
        m.trim_end_matches('0').trim_end_matches('.')
    } else {
        m
    }
}

/// A number for JSON: `null` for a non-finite one (results.json never carries NaN, and a missing value
/// never reads as a real 0).
pub fn json(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// A speed in rpm as an angular velocity in rad/s (2π/60 per rpm): the one conversion every analysis uses.
pub fn rad_s(rpm: f64) -> f64 {
    rpm * std::f64::consts::TAU / 60.0
}

/// An angular velocity in rad/s as a speed in rpm (the inverse of [`rad_s`]).
pub fn rpm(rad_s: f64) -> f64 {
    rad_s * 60.0 / std::f64::consts::TAU
}

/// "1 group", "3 groups": a count with the right number.
pub fn count(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

/// One CSV cell: quoted when it holds a separator, quote or line break (RFC 4180), and never a formula a
/// spreadsheet would run: text that begins with `=`, `+`, `-`, `@`, a tab or a carriage return (and is not
/// a number) gets a leading `'` (OWASP's rule against CSV injection).
pub fn csv_cell(s: &str) -> String {
    let risky = s.starts_with(['=', '+', '-', '@', '\t', '\r']) && s.trim().parse::<f64>().is_err();
    let s = if risky { format!("'{s}") } else { s.to_string() };
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s
    }
}

/// An axis label as an ASCII snake_case CSV header with its unit: "Frequency (Hz)" → `frequency_hz`,
/// "Acceleration (m/s²)" → `acceleration_m_s2`, "ζ at 0 rpm (–)" → `zeta_at_0_rpm`.
pub fn snake(label: &str) -> String {
    let mut out = String::new();
    for c in label.chars() {
        let rep: &str = match c {
            'ζ' => "zeta",
            'η' => "eta",
            'ω' | 'Ω' => "omega",
            'ψ' => "psi",
            'ρ' => "rho",
            'ε' => "epsilon",
            'μ' => "u",
            'α' => "alpha",
            'δ' => "delta",
            'φ' => "phi",
            'θ' => "theta",
            '²' => "2",
            '³' => "3",
            '⁻' => "_inv_",
            '¹' => "",
            '%' => "percent",
            '°' => "deg",
            '±' => "pm",
            _ if c.is_ascii_alphanumeric() => {
                out.push(c.to_ascii_lowercase());
                continue;
            }
            _ => "_",
        };
        out.push_str(rep);
    }
    let mut s = String::new();
    for part in out.split('_').filter(|p| !p.is_empty()) {
        if !s.is_empty() {
            s.push('_');
        }
        s.push_str(part);
    }
    if s.is_empty() {
        "value".into()
    } else {
        s
    }
}

/// A number for a data CSV: the shortest text that reads back as the same f64 (plain for integers and for
/// magnitudes from 1e-5 to 1e15, otherwise with an exponent, `1.25e-9`); empty for a missing (non-finite)
/// value.
pub fn data_cell(x: f64) -> String {
    if !x.is_finite() {
        return String::new();
    }
    let a = x.abs();
    if a == 0.0 || (1e-5..1e15).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn formats() {
        assert_eq!(fixed(743.249, 1), "743.2");
        assert_eq!(fixed(-0.0001, 1), "0.0");
        assert_eq!(fixed(f64::NAN, 1), "—");
        assert_eq!(sig(1.25e7, 3), "1.25e7");
        assert_eq!(sig(0.01, 2), "0.010");
        assert_eq!(sig(5.43, 3), "5.43");
        assert_eq!(sig(100000000.0, 3), "1e8");
        assert_eq!(short(3.0), "3");
        assert_eq!(short(90.0), "90");
        assert_eq!(short(0.432), "0.432");
        assert_eq!(short(1.25e7), "1.25e7");
    }

    #[test]
    fn data_cells_round_trip() {
        for x in
            [0.0, -0.0, 1.0, 3.0, 1.0 / 3.0, 1e-9, 2.5e-300, 6.02e23, 123456.789, -4.2e-6, f64::MAX, f64::MIN_POSITIVE]
        {
            let s = data_cell(x);
            assert_eq!(s.parse::<f64>().unwrap(), x, "{s}");
            assert!(s.len() < 26, "{s}");
        }
        assert_eq!(data_cell(2.0), "2");
        assert_eq!(data_cell(1e-9), "1e-9");
        assert_eq!(data_cell(f64::NAN), "");
    }
}
