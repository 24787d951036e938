//! The one place that writes SVG markup. Coordinates are written with two decimals (sub-pixel, so an
//! enlarged curve or a gear circle stays smooth), the picture scales with its `viewBox`, and text is SVG
//! text in the system font stack, laid out by the viewer. No ids are written: many figures share one page.

use std::fmt::Write;

/// The font stack of every figure (the report's own).
pub const FONT: &str = "system-ui, -apple-system, 'Segoe UI', Roboto, Helvetica, Arial, sans-serif";

/// A colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rgb(pub u8, pub u8, pub u8);

impl Rgb {
    fn hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.0, self.1, self.2)
    }
}

/// How a text is anchored at its point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    /// Its left end at the point.
    Start,
    /// Centred on the point.
    Middle,
    /// Its right end at the point.
    End,
}

/// A number as an SVG coordinate: two decimals, trailing zeros dropped, never `-0`.
pub fn n(v: f64) -> String {
    let v = if v.is_finite() { (v * 100.0).round() / 100.0 } else { 0.0 };
    let mut t = format!("{v:.2}");
    t = t.trim_end_matches('0').trim_end_matches('.').to_string();
    if t == "-0" {
        "0".into()
    } else {
        t
    }
}

/// Escapes text for markup.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    // Hidden characters (NUL, bidirectional overrides) shown as their code points: what is drawn is there.
    for c in crate::input::names::visible(s).chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// The estimated width (px) of a text at `size` px (no font metrics here: the viewer lays text out):
/// 0.6·size per character, which bounds the sans-serif fonts of the stack.
pub fn text_width(s: &str, size: f64) -> f64 {
    0.6 * size * s.chars().count() as f64
}

/// A stroke: colour, width and an optional dash pattern.
#[derive(Debug, Clone, Copy)]
pub struct Stroke {
    /// Colour.
    pub colour: Rgb,
    /// Width, px.
    pub width: f64,
    /// Dash and gap, px.
    pub dash: Option<(f64, f64)>,
}

impl Stroke {
    /// A solid stroke.
    pub fn solid(colour: Rgb, width: f64) -> Stroke {
        Stroke { colour, width, dash: None }
    }
    fn attrs(&self) -> String {
        let mut s = format!(" stroke=\"{}\" stroke-width=\"{}\"", self.colour.hex(), n(self.width));
        if let Some((d, g)) = self.dash {
            let _ = write!(s, " stroke-dasharray=\"{} {}\"", n(d), n(g));
        }
        s
    }
}

/// An SVG document being written.
pub struct Svg {
    out: String,
    open: usize,
}

impl Svg {
    /// A `w`×`h` picture (px at its natural size; it scales down with the page), with a class naming what
    /// it is (`chart`, `mode-shape`) and an accessible title.
    pub fn new(w: f64, h: f64, class: &str, title: &str) -> Svg {
        let mut out = String::new();
        let _ = write!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"{class}\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" font-family=\"{FONT}\" role=\"img\"><title>{}</title>\n<rect class=\"bg\" x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n",
            n(w),
            n(h),
            n(w),
            n(h),
            escape(title),
            n(w),
            n(h)
        );
        Svg { out, open: 0 }
    }

    /// A raster picture (PNG) stretched over the rectangle at `at` of `size`.
    pub fn image_png(&mut self, at: (f64, f64), size: (f64, f64), png: &[u8]) {
        let _ = writeln!(
            self.out,
            "<image x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" preserveAspectRatio=\"none\" href=\"data:image/png;base64,{}\"/>",
            n(at.0),
            n(at.1),
            n(size.0),
            n(size.1),
            base64(png)
        );
    }

    /// Opens a group with a class (closed by [`Svg::close`]).
    pub fn group(&mut self, class: &str) {
        let _ = writeln!(self.out, "<g class=\"{class}\">");
        self.open += 1;
    }

    /// Opens a group with a class and `data-` attributes (names and values, escaped), which the report's
    /// datatip script reads: a panel's axes, a series' name.
    pub fn group_data(&mut self, class: &str, data: &[(&str, &str)]) {
        let mut a = String::new();
        for (k, v) in data {
            let _ = write!(a, " data-{k}=\"{}\"", escape(v));
        }
        let _ = writeln!(self.out, "<g class=\"{class}\"{a}>");
        self.open += 1;
    }

    /// Opens a group with a transform.
    pub fn group_transform(&mut self, class: &str, transform: &str) {
        let _ = writeln!(self.out, "<g class=\"{class}\" transform=\"{transform}\">");
        self.open += 1;
    }

    /// Closes the innermost group.
    pub fn close(&mut self) {
        if self.open > 0 {
            self.out.push_str("</g>\n");
            self.open -= 1;
        }
    }

    /// A straight line.
    pub fn line(&mut self, a: (f64, f64), b: (f64, f64), s: Stroke) {
        let _ = writeln!(
            self.out,
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"{} stroke-linecap=\"butt\"/>",
            n(a.0),
            n(a.1),
            n(b.0),
            n(b.1),
            s.attrs()
        );
    }

    /// A polyline of at least two points (fewer draw nothing).
    pub fn polyline(&mut self, pts: &[(f64, f64)], s: Stroke) {
        if pts.len() < 2 {
            return;
        }
        let mut p = String::with_capacity(pts.len() * 14);
        for (k, q) in pts.iter().enumerate() {
            if k > 0 {
                p.push(' ');
            }
            let _ = write!(p, "{},{}", n(q.0), n(q.1));
        }
        let _ = writeln!(
            self.out,
            "<polyline points=\"{p}\" fill=\"none\"{} stroke-linejoin=\"round\" stroke-linecap=\"round\"/>",
            s.attrs()
        );
    }

    /// A closed polygon outline.
    pub fn polygon(&mut self, pts: &[(f64, f64)], s: Stroke) {
        if pts.len() < 3 {
            return;
        }
        let p: Vec<String> = pts.iter().map(|q| format!("{},{}", n(q.0), n(q.1))).collect();
        let _ = writeln!(
            self.out,
            "<polygon points=\"{}\" fill=\"none\"{} stroke-linejoin=\"round\"/>",
            p.join(" "),
            s.attrs()
        );
    }

    /// A circle, stroked and/or filled.
    pub fn circle(&mut self, c: (f64, f64), r: f64, stroke: Option<Stroke>, fill: Option<Rgb>) {
        let _ = writeln!(
            self.out,
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"{}/>",
            n(c.0),
            n(c.1),
            n(r),
            fill.map_or("none".to_string(), Rgb::hex),
            stroke.map_or(String::new(), |s| s.attrs())
        );
    }

    /// A rectangle, stroked and/or filled, with a class.
    pub fn rect(&mut self, class: &str, at: (f64, f64), size: (f64, f64), stroke: Option<Stroke>, fill: Option<Rgb>) {
        let _ = writeln!(
            self.out,
            "<rect class=\"{class}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"{}/>",
            n(at.0),
            n(at.1),
            n(size.0),
            n(size.1),
            fill.map_or("none".to_string(), Rgb::hex),
            stroke.map_or(String::new(), |s| s.attrs())
        );
    }

    /// A path through the points relative to `c` (a marker shape), closed; `data-c` names its centre for the
    /// datatip script.
    pub fn marker_path(&mut self, c: (f64, f64), rel: &[(f64, f64)], s: Stroke) {
        let mut d = String::new();
        for (k, q) in rel.iter().enumerate() {
            let _ = write!(d, "{}{} {}", if k == 0 { "M" } else { " L" }, n(c.0 + q.0), n(c.1 + q.1));
        }
        d.push_str(" Z");
        let _ = writeln!(self.out, "<path d=\"{d}\" data-c=\"{},{}\" fill=\"none\"{}/>", n(c.0), n(c.1), s.attrs());
    }

    /// An axis label (centred, `vertical` for a y axis), marked as such for the figure lint.
    pub fn axis_label(&mut self, at: (f64, f64), s: &str, size: f64, vertical: bool) {
        self.out.push_str("<g class=\"axis-label\">");
        self.text(at, s, size, Anchor::Middle, Rgb(20, 20, 20), vertical);
        self.out.push_str("</g>\n");
    }

    /// A text at its baseline point. `vertical` turns it to read upwards (a y-axis label).
    pub fn text(&mut self, at: (f64, f64), s: &str, size: f64, anchor: Anchor, colour: Rgb, vertical: bool) {
        let anchor = match anchor {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        };
        let turn = if vertical { format!(" transform=\"rotate(-90 {} {})\"", n(at.0), n(at.1)) } else { String::new() };
        let _ = writeln!(
            self.out,
            "<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"{anchor}\" fill=\"{}\"{turn}>{}</text>",
            n(at.0),
            n(at.1),
            n(size),
            colour.hex(),
            escape(s)
        );
    }

    /// A SMIL `animateTransform` inside the open group: `values` (one per key time, evenly spaced) over
    /// `seconds`, repeated; `additive` adds it to an animation before it.
    pub fn animate(&mut self, kind: &str, values: &[String], seconds: f64, additive: bool) {
        let _ = writeln!(
            self.out,
            "<animateTransform attributeName=\"transform\" type=\"{kind}\" values=\"{}\" dur=\"{}s\" repeatCount=\"indefinite\"{}/>",
            values.join(";"),
            n(seconds),
            if additive { " additive=\"sum\"" } else { "" }
        );
    }

    /// The finished document.
    pub fn finish(mut self) -> String {
        while self.open > 0 {
            self.close();
        }
        self.out.push_str("</svg>\n");
        self.out
    }
}

/// Standard base64 (RFC 4648, with padding).
pub fn base64(b: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(b.len().div_ceil(3) * 4);
    for c in b.chunks(3) {
        let v =
            (u32::from(c[0]) << 16) | (u32::from(*c.get(1).unwrap_or(&0)) << 8) | u32::from(*c.get(2).unwrap_or(&0));
        for k in 0..4 {
            if k <= c.len() {
                out.push(A[((v >> (18 - 6 * k)) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// An 8-bit RGB PNG of `w`×`h` pixels (rows top first), zlib-compressed.
pub fn png(w: usize, h: usize, rgb: &[[u8; 3]]) -> Vec<u8> {
    use std::io::Write as _;
    fn crc(data: &[u8]) -> u32 {
        let mut c = 0xffff_ffffu32;
        for &b in data {
            c ^= u32::from(b);
            for _ in 0..8 {
                c = if c & 1 != 0 { 0xedb8_8320 ^ (c >> 1) } else { c >> 1 };
            }
        }
        !c
    }
    fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
        out.extend_from_slice(&(data.len() as u32).to_be_bytes());
        let mut body = kind.to_vec();
        body.extend_from_slice(data);
        out.extend_from_slice(&body);
        out.extend_from_slice(&crc(&body).to_be_bytes());
    }
    let mut raw = Vec::with_capacity(h * (3 * w + 1));
    for row in 0..h {
        raw.push(0u8);
        for px in &rgb[row * w..(row + 1) * w] {
            raw.extend_from_slice(px);
        }
    }
    let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
    let _ = z.write_all(&raw);
    let idat = z.finish().unwrap_or_default();
    let mut out = vec![0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];
    let mut ihdr = Vec::new();
    ihdr.extend_from_slice(&(w as u32).to_be_bytes());
    ihdr.extend_from_slice(&(h as u32).to_be_bytes());
    ihdr.extend_from_slice(&[8, 2, 0, 0, 0]);
    chunk(&mut out, b"IHDR", &ihdr);
    chunk(&mut out, b"IDAT", &idat);
    chunk(&mut out, b"IEND", &[]);
    out
}

#[cfg(test)]
mod png_tests {
    #[test]
    fn base64_matches_rfc_4648_vectors() {
        for (a, b) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(super::base64(a.as_bytes()), b);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coordinates_are_sub_pixel_and_never_minus_zero() {
        assert_eq!(n(1.234_56), "1.23");
        assert_eq!(n(-0.001), "0");
        assert_eq!(n(10.0), "10");
        assert_eq!(n(2.5), "2.5");
        assert_eq!(n(f64::NAN), "0");
        let mut s = Svg::new(100.0, 50.0, "chart", "a <b>");
        s.polyline(&[(0.0, 0.0)], Stroke::solid(Rgb(0, 0, 0), 1.0));
        s.text((1.0, 2.0), "x & y", 12.0, Anchor::Middle, Rgb(0, 0, 0), false);
        let out = s.finish();
        assert!(!out.contains("<polyline"), "one point draws nothing");
        assert!(out.contains(">x &amp; y</text>") && out.contains("<title>a &lt;b&gt;</title>"));
        assert!(out.contains("viewBox=\"0 0 100 50\""));
    }
}
