//! Writing UFF: datasets 151 (header), 164 (units) and 58 (functions), as pyuff and test software read them.

use super::Function;
use crate::numerics::C64;
use crate::recording::uff::axis_si;
use crate::recording::uff::encoding::{encode, Encoding};
use crate::recording::uff::frf_axes;
use crate::recording::uff::Units;
use std::fmt::Write;

/// A number in Fortran `E` form, right-aligned in `width`: `-1.234567890123E+00`.
pub(super) fn e(v: f64, width: usize, decimals: usize) -> String {
    let t = format!("{v:.decimals$E}");
    let (m, x) = t.split_once('E').unwrap_or((&t, "0"));
    let x: i32 = x.parse().unwrap_or(0);
    format!("{:>width$}", format!("{m}E{}{:02}", if x < 0 { '-' } else { '+' }, x.abs()))
}

impl Function {
    /// The factor that turns the ordinate into SI: the numerator's over the denominator's (an FRF's force,
    /// where the denominator has a data type), each by [`axis_si`]. `Err` names the unit not converted.
    pub fn ordinate_si(&self) -> std::result::Result<f64, String> {
        // A label may hold an FRF's whole unit on the numerator (`g/N`, `(1/N)*(m/s²)`).
        let num = axis_si(&self.axes[1], self.units.as_ref())?;
        let den = if self.axes[2].data_type != 0 || !self.axes[2].units.trim().is_empty() {
            axis_si(&self.axes[2], self.units.as_ref())?
        } else {
            1.0
        };
        Ok(num / den)
    }
}

impl Function {
    /// A complex FRF (function type 4) named `name` (ID line 1) and described by `what` (ID line 2), of the
    /// ordinate data type `data_type` (8 displacement, 11 velocity, 12 acceleration) over force; written with
    /// an even abscissa when the frequencies are evenly spaced.
    pub fn frf(
        name: String,
        what: &str,
        response: (String, i64, i32),
        reference: (String, i64, i32),
        x: Vec<f64>,
        y: Vec<C64>,
        data_type: i32,
    ) -> Function {
        let even = x.len() < 3 || {
            let dx = x[1] - x[0];
            x.windows(2).all(|w| ((w[1] - w[0]) - dx).abs() <= 1e-9 * dx.abs().max(f64::MIN_POSITIVE))
        };
        Function {
            id: [name, what.to_string(), "NONE".into(), "NONE".into(), "NONE".into()],
            function_type: 4,
            response,
            reference,
            x,
            y,
            complex: true,
            even,
            axes: frf_axes(data_type),
            units: None,
            verbatim: None,
        }
    }
}

/// Datasets 151 (header: `description`, written by gearlab; no dates, so reruns are byte-identical) and 164
/// (SI units), which open every UFF file gearlab writes.
pub fn write_header(description: &str) -> String {
    let mut s = String::new();
    let text = |t: &str| {
        let t: String = t.chars().take(80).collect();
        if t.trim().is_empty() {
            "NONE".to_string()
        } else {
            t
        }
    };
    let program = format!("gearlab {}", env!("CARGO_PKG_VERSION"));
    let _ = writeln!(s, "{:>6}\n{:>6}", -1, 151);
    for l in ["NONE", description, &program] {
        let _ = writeln!(s, "{}", text(l));
    }
    // Records 4 and 5: date, time (blank), database version, subversion and file type.
    for _ in 0..2 {
        let _ = writeln!(s, "{:20}{:>10}{:>10}{:>10}", "", 0, 0, 0);
    }
    let _ = writeln!(s, "{}", text(&program));
    let _ = writeln!(s, "{:20}", "");
    let _ = writeln!(s, "{:>6}", -1);
    write164(&mut s, &Units::si());
    s
}

/// Dataset 164: the units the datasets after it are in.
fn write164(s: &mut String, u: &Units) {
    let _ = writeln!(s, "{:>6}\n{:>6}", -1, 164);
    let _ = writeln!(
        s,
        "{:>10}{:<20}{:>10}",
        u.code,
        u.description.chars().take(20).collect::<String>(),
        u.temperature_mode
    );
    let d = |v: f64| e(v, 25, 16).replace('E', "D");
    let _ = writeln!(s, "{}{}{}", d(u.length), d(u.force), d(u.temperature));
    let _ = writeln!(s, "{}", d(u.temperature_offset));
    let _ = writeln!(s, "{:>6}", -1);
}

/// [`write`] as the bytes of a file: in Windows-1252 where a function was read from a Windows-1252 file
/// and every character of the text has a byte there (its records then come back byte for byte), else
/// UTF-8.
pub fn write_bytes(functions: &[Function]) -> Vec<u8> {
    let text = write(functions);
    let windows = functions.iter().any(|f| f.verbatim.as_ref().is_some_and(|v| v.encoding == Encoding::Windows1252));
    let encoding = if windows { Encoding::Windows1252 } else { Encoding::Utf8 };
    encode(&text, encoding).unwrap_or_else(|| text.into_bytes())
}

/// Writes datasets 58 (ASCII, double precision) as read by [`read`] and by other UFF readers: even
/// spacing as `4E20.12` lines; uneven as the format lays it out, each abscissa in `E13.5` (six digits)
/// before its value in `E20.12`. A function read from a file whose header fields are unchanged gets its
/// records 1–6 and 8–11 back as the file held them (record 7 describes the values as written), after a
/// dataset 164 of its file's units where those are not SI.
pub fn write(functions: &[Function]) -> String {
    let mut s = write_header(functions.first().map_or("", |f| f.id[1].as_str()));
    let mut units = Units::si();
    for f in functions {
        let u = f.units.clone().unwrap_or_else(Units::si);
        if u != units {
            write164(&mut s, &u);
            units = u;
        }
        let _ = writeln!(s, "{:>6}\n{:>6}", -1, 58);
        let verbatim = f.verbatim.as_deref().filter(|v| v.records.len() == 11 && v.fields == f.header58());
        if let Some(v) = verbatim {
            for l in &v.records[..6] {
                let _ = writeln!(s, "{l}");
            }
        } else {
            header6(&mut s, f);
        }
        record7(&mut s, f);
        if let Some(v) = verbatim {
            for l in &v.records[7..] {
                let _ = writeln!(s, "{l}");
            }
        } else {
            for a in &f.axes {
                let _ = writeln!(
                    s,
                    "{:>10}{:>5}{:>5}{:>5} {:<20} {:<20}",
                    a.data_type,
                    a.length_exp,
                    a.force_exp,
                    a.temperature_exp,
                    a.label.chars().take(20).collect::<String>(),
                    a.units.chars().take(20).collect::<String>()
                );
            }
        }
        values(&mut s, f);
        let _ = writeln!(s, "{:>6}", -1);
    }
    s
}

/// Records 1–6: the ID lines, then type, response and reference.
fn header6(s: &mut String, f: &Function) {
    for l in &f.id {
        let l: String = l.chars().take(80).collect();
        let _ = writeln!(s, "{}", if l.is_empty() { "NONE".to_string() } else { l });
    }
    let name = |n: &str| format!("{:<10}", n.chars().take(10).collect::<String>());
    let _ = writeln!(
        s,
        "{:>5}{:>10}{:>5}{:>10} {}{:>10}{:>4} {}{:>10}{:>4}",
        f.function_type,
        1,
        1,
        0,
        name(&f.response.0),
        f.response.1,
        f.response.2,
        name(&f.reference.0),
        f.reference.1,
        f.reference.2
    );
}

/// Whether the abscissa is written as minimum and increment: even spacing whose E13.5 (six digits)
/// minimum and increment give the abscissa back to 1e-12; otherwise every abscissa is written beside its
/// value.
fn written_even(f: &Function) -> bool {
    let dx = increment(f);
    let six = |v: f64| e(v, 13, 5).trim().parse::<f64>().unwrap_or(f64::NAN);
    f.even
        && f.x.len() > 1
        && f.x
            .iter()
            .enumerate()
            .all(|(k, x)| (six(f.x[0]) + k as f64 * six(dx) - x).abs() <= 1e-12 * x.abs().max(dx.abs()))
}

fn increment(f: &Function) -> f64 {
    if f.x.len() > 1 {
        (f.x[f.x.len() - 1] - f.x[0]) / (f.x.len() - 1) as f64
    } else {
        0.0
    }
}

/// Record 7: ordinate data type (double precision), number of values, spacing, minimum, increment, z.
fn record7(s: &mut String, f: &Function) {
    let (even, dx) = (written_even(f), increment(f));
    let _ = writeln!(
        s,
        "{:>10}{:>10}{:>10}{}{}{}",
        if f.complex { 6 } else { 4 },
        f.y.len(),
        i32::from(even),
        e(if even { f.x[0] } else { 0.0 }, 13, 5),
        e(if even { dx } else { 0.0 }, 13, 5),
        e(0.0, 13, 5)
    );
}

/// Records 12 on: the values (and the abscissa where it is uneven).
fn values(s: &mut String, f: &Function) {
    let even = written_even(f);
    if even {
        // Four E20.12 a line (two complex values).
        let nums: Vec<f64> = f.y.iter().flat_map(|y| if f.complex { vec![y.re, y.im] } else { vec![y.re] }).collect();
        for line in nums.chunks(4) {
            let _ = writeln!(s, "{}", line.iter().map(|v| e(*v, 20, 12)).collect::<String>());
        }
    } else if f.complex {
        // Uneven complex: `E13.5,2E20.12`, one value a line (the format gives the abscissa six digits).
        for (x, y) in f.x.iter().zip(&f.y) {
            let _ = writeln!(s, "{}{}{}", e(*x, 13, 5), e(y.re, 20, 12), e(y.im, 20, 12));
        }
    } else {
        // Uneven real: `2(E13.5,E20.12)`.
        let pairs: Vec<(f64, f64)> = f.x.iter().zip(&f.y).map(|(x, y)| (*x, y.re)).collect();
        for line in pairs.chunks(2) {
            let _ = writeln!(
                s,
                "{}",
                line.iter().map(|(x, v)| format!("{}{}", e(*x, 13, 5), e(*v, 20, 12))).collect::<String>()
            );
        }
    }
}

/// A gear coordinate `body.dir` (`carrier.x`, `planet2.tangential`, `sun.u`) as a UFF entity name, node
/// and direction: nodes carrier 1, ring 2, sun 3, planet n 3 + n; directions x (radial) 1, y (tangential)
/// 2, u 6 (the rotational coordinate u = r·θ, in metres, where test software expects RZ).
pub fn gear_dof(c: &str) -> (String, i64, i32) {
    let (body, dir) = c.split_once('.').unwrap_or((c, ""));
    let node = match body {
        "carrier" => 1,
        "ring" => 2,
        "sun" => 3,
        p => p.strip_prefix("planet").and_then(|n| n.parse::<i64>().ok()).map_or(0, |n| 3 + n),
    };
    let dir = match dir {
        "x" | "radial" => 1,
        "y" | "tangential" => 2,
        "u" => 6,
        _ => 0,
    };
    (body.chars().take(10).collect(), node, dir)
}
