//! Units as instrument files label them, to SI: names (`m/s^2`, `g`, `lbf`, `in/s`, `µm`, `Pa`, `V`, `rpm`)
//! and their products, quotients and powers, the way test software composes them (`(1/N)*(m/s²)`, `g/lbf`,
//! `m/s/s`, `m s^-2`, `m·s⁻²`, `mm/s2/N`), in UTF-8 or Latin-1 (`²`, `³`, `µ`, `°`).
//!
//! Grammar: a unit is factors joined by `*`, `·`, `.` or a space (product) or `/` (quotient, left to right:
//! `m/s/s` is m/s²); a factor is a name or a parenthesised unit or `1`, with an optional power (`^2`,
//! `^-1`, `**2`, `²`, `⁻¹`, or digits right after a name: `s2`). Every name of [`UNITS`] is a whole unit
//! (no free prefixes: `mm` is a name, `mN` is one too, `Mm` is not), so nothing is guessed. `g` is standard
//! gravity (9.80665 m/s²), as in every vibration file, never the gram.

/// A unit: its factor to SI and its dimension, the exponents of length, mass, time and current.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// What one of it is in SI.
    pub factor: f64,
    /// Exponents of m, kg, s, A.
    pub dim: [i8; 4],
}

impl Unit {
    /// The unit 1.
    pub const ONE: Unit = Unit { factor: 1.0, dim: [0; 4] };

    /// This unit to the power `k`.
    pub fn pow(self, k: i32) -> Option<Unit> {
        let mut dim = [0i8; 4];
        for (d, s) in dim.iter_mut().zip(self.dim) {
            *d = i8::try_from(i32::from(s).checked_mul(k)?).ok()?;
        }
        Some(Unit { factor: self.factor.powi(k), dim })
    }

    /// The product of two units.
    pub fn times(self, o: Unit) -> Option<Unit> {
        let mut dim = [0i8; 4];
        for ((d, a), b) in dim.iter_mut().zip(self.dim).zip(o.dim) {
            *d = a.checked_add(b)?;
        }
        Some(Unit { factor: self.factor * o.factor, dim })
    }

    /// The quantity an FRF of this unit is (response over force): receptance, mobility, accelerance.
    pub fn frf_order(&self) -> Option<i32> {
        match self.dim {
            [0, -1, 2, 0] => Some(0),
            [0, -1, 1, 0] => Some(1),
            [0, -1, 0, 0] => Some(2),
            _ => None,
        }
    }
}

const L: [i8; 4] = [1, 0, 0, 0];
const T: [i8; 4] = [0, 0, 1, 0];
const ACC: [i8; 4] = [1, 0, -2, 0];
const VEL: [i8; 4] = [1, 0, -1, 0];
const FORCE: [i8; 4] = [1, 1, -2, 0];
const PRESSURE: [i8; 4] = [-1, 1, -2, 0];
const VOLT: [i8; 4] = [2, 1, -3, -1];
const RATE: [i8; 4] = [0, 0, -1, 0];
const NONE: [i8; 4] = [0; 4];

/// The unit names read, with their SI factors and dimensions (the table README shows).
pub const UNITS: &[(&str, f64, [i8; 4])] = &[
    ("m", 1.0, L),
    ("mm", 1e-3, L),
    ("cm", 1e-2, L),
    ("um", 1e-6, L),
    ("µm", 1e-6, L),
    ("μm", 1e-6, L),
    ("micron", 1e-6, L),
    ("nm", 1e-9, L),
    ("in", 0.0254, L),
    ("inch", 0.0254, L),
    ("mil", 2.54e-5, L),
    ("ft", 0.3048, L),
    ("s", 1.0, T),
    ("sec", 1.0, T),
    ("ms", 1e-3, T),
    ("us", 1e-6, T),
    ("µs", 1e-6, T),
    ("min", 60.0, T),
    ("g", 9.80665, ACC),
    ("gn", 9.80665, ACC),
    ("g_n", 9.80665, ACC),
    ("g0", 9.80665, ACC),
    ("mg", 9.80665e-3, ACC),
    ("ips", 0.0254, VEL),
    ("kg", 1.0, [0, 1, 0, 0]),
    ("N", 1.0, FORCE),
    ("newton", 1.0, FORCE),
    ("mN", 1e-3, FORCE),
    ("kN", 1e3, FORCE),
    ("lbf", 4.448_221_615_260_5, FORCE),
    ("kgf", 9.80665, FORCE),
    ("Pa", 1.0, PRESSURE),
    ("kPa", 1e3, PRESSURE),
    ("MPa", 1e6, PRESSURE),
    ("bar", 1e5, PRESSURE),
    ("mbar", 100.0, PRESSURE),
    ("psi", 6_894.757_293_168_361, PRESSURE),
    ("V", 1.0, VOLT),
    ("Volts", 1.0, VOLT),
    ("volts", 1.0, VOLT),
    ("mV", 1e-3, VOLT),
    ("uV", 1e-6, VOLT),
    ("µV", 1e-6, VOLT),
    ("rad", 1.0, NONE),
    ("deg", std::f64::consts::PI / 180.0, NONE),
    ("°", std::f64::consts::PI / 180.0, NONE),
    ("rev", std::f64::consts::TAU, NONE),
    ("dps", std::f64::consts::PI / 180.0, RATE),
    ("rpm", std::f64::consts::TAU / 60.0, RATE),
    ("RPM", std::f64::consts::TAU / 60.0, RATE),
];

fn atom(name: &str) -> Option<Unit> {
    UNITS.iter().find(|u| u.0 == name).map(|u| Unit { factor: u.1, dim: u.2 })
}

/// Superscript digits and minus as ASCII.
fn superscript(c: char) -> Option<char> {
    Some(match c {
        '⁰' => '0',
        '¹' => '1',
        '²' => '2',
        '³' => '3',
        '⁴' => '4',
        '⁻' => '-',
        _ => return None,
    })
}

struct Parser<'a> {
    s: &'a [char],
    at: usize,
}

impl Parser<'_> {
    fn peek(&self) -> Option<char> {
        self.s.get(self.at).copied()
    }

    fn spaces(&mut self) {
        while self.peek() == Some(' ') {
            self.at += 1;
        }
    }

    /// An optional power: `^k`, `**k`, superscripts, or (`digits`) digits right after a name.
    fn power(&mut self, digits: bool) -> Option<i32> {
        let mut text = String::new();
        if self.peek() == Some('^') {
            self.at += 1;
        } else if self.peek() == Some('*') && self.s.get(self.at + 1) == Some(&'*') {
            self.at += 2;
        } else if self.peek().and_then(superscript).is_some() {
            while let Some(c) = self.peek().and_then(superscript) {
                text.push(c);
                self.at += 1;
            }
            return text.parse().ok();
        } else if !(digits && self.peek().is_some_and(|c| c.is_ascii_digit())) {
            return Some(1);
        }
        let paren = self.peek() == Some('(');
        if paren {
            self.at += 1;
        }
        if matches!(self.peek(), Some('-' | '+')) {
            text.push(self.peek()?);
            self.at += 1;
        }
        while let Some(c) = self.peek().filter(|c| c.is_ascii_digit()) {
            text.push(c);
            self.at += 1;
        }
        if paren {
            (self.peek() == Some(')')).then_some(())?;
            self.at += 1;
        }
        text.parse().ok()
    }

    fn factor(&mut self) -> Option<Unit> {
        self.spaces();
        let base = match self.peek()? {
            '(' => {
                self.at += 1;
                let u = self.product()?;
                self.spaces();
                (self.peek() == Some(')')).then_some(())?;
                self.at += 1;
                return u.pow(self.power(false)?);
            }
            '1' => {
                self.at += 1;
                Unit::ONE
            }
            _ => {
                let start = self.at;
                while self.peek().is_some_and(|c| c.is_alphabetic() || c == '_' || c == '°' || c == 'µ') {
                    self.at += 1;
                }
                let name: String = self.s[start..self.at].iter().collect();
                // A name that ends in a digit (`g0`) before digits as a power (`s2`).
                if self.peek() == Some('0') && atom(&format!("{name}0")).is_some() {
                    self.at += 1;
                    atom(&format!("{name}0"))?
                } else {
                    atom(&name)?
                }
            }
        };
        base.pow(self.power(true)?)
    }

    fn product(&mut self) -> Option<Unit> {
        let mut u = self.factor()?;
        loop {
            self.spaces();
            match self.peek() {
                Some('/') => {
                    self.at += 1;
                    u = u.times(self.factor()?.pow(-1)?)?;
                }
                Some('*' | '·' | '.' | '×') => {
                    self.at += 1;
                    u = u.times(self.factor()?)?;
                }
                Some(c) if c != ')' && self.s.get(self.at.wrapping_sub(1)) == Some(&' ') => {
                    u = u.times(self.factor()?)?;
                }
                _ => return Some(u),
            }
        }
    }
}

/// The unit a label names, `None` where it is not one gearlab converts. A blank label is 1 (SI).
pub fn parse(label: &str) -> Option<Unit> {
    let chars: Vec<char> = label.trim().chars().collect();
    if chars.is_empty() {
        return Some(Unit::ONE);
    }
    let mut p = Parser { s: &chars, at: 0 };
    let u = p.product()?;
    p.spaces();
    (p.at == chars.len()).then_some(u)
}

/// The units read, for hints: the names, and that they combine.
pub fn read_list() -> String {
    let names: Vec<&str> = UNITS.iter().map(|u| u.0).collect();
    format!(
        "units read: {}; and their products, quotients and powers (`m/s^2/N`, `(1/N)*(m/s²)`, `g/lbf`, `m s^-2`)",
        names.join(", ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(s: &str) -> f64 {
        parse(s).unwrap_or_else(|| panic!("`{s}` should parse")).factor
    }

    #[test]
    fn compound_units_convert_as_their_parts() {
        let g = 9.80665;
        for (s, want) in [
            ("m/s^2", 1.0),
            ("m/s²", 1.0),
            ("m·s⁻²", 1.0),
            ("m s^-2", 1.0),
            ("m/s/s", 1.0),
            ("m/(s^2)", 1.0),
            ("mm/s2", 1e-3),
            ("(1/N)*(m/s²)", 1.0),
            ("g/N", g),
            ("g/lbf", g / 4.448_221_615_260_5),
            ("(m/s^2)/N", 1.0),
            ("mm/s/N", 1e-3),
            ("in/lbf", 0.0254 / 4.448_221_615_260_5),
            ("µm", 1e-6),
            ("g0", g),
            ("g^2/Hz", f64::NAN),
            ("kN", 1e3),
            ("rev/min", std::f64::consts::TAU / 60.0),
            ("deg/s", std::f64::consts::PI / 180.0),
            ("°/s", std::f64::consts::PI / 180.0),
            ("N*m", 1.0),
            ("", 1.0),
        ] {
            if want.is_nan() {
                assert!(parse(s).is_none(), "`{s}` has Hz, not read");
            } else {
                assert!((f(s) - want).abs() <= 1e-15 * want, "`{s}`: {} vs {want}", f(s));
            }
        }
    }

    #[test]
    fn dimensions_say_which_frf_a_unit_is() {
        assert_eq!(parse("m/N").unwrap().frf_order(), Some(0));
        assert_eq!(parse("in/s/lbf").unwrap().frf_order(), Some(1));
        assert_eq!(parse("(1/N)*(m/s²)").unwrap().frf_order(), Some(2));
        assert_eq!(parse("g/N").unwrap().frf_order(), Some(2));
        assert_eq!(parse("m/s^2").unwrap().frf_order(), None);
        assert_eq!(parse("N").unwrap().dim, [1, 1, -2, 0]);
    }

    #[test]
    fn labels_that_are_not_units_are_refused() {
        for s in ["EU", "m/", "(m/s", "m^", "m/s^2x", "Mm", "1/", "m//s", "m^(2", "^2"] {
            assert!(parse(s).is_none(), "`{s}` should be refused");
        }
    }
}
