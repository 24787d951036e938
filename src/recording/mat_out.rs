//! Writing MAT level 5 (what MATLAB's `save -v7` without compression and `scipy.io.savemat` write, and what
//! `load`, `scipy.io.loadmat` and every MAT reader take): the 128-byte header, then one `miMATRIX` element
//! a variable, little-endian, each element padded to 8 bytes. Double matrices, real or complex, and char
//! rows (UTF-16 code units, `miUINT16`).

/// A variable's value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A real double matrix: rows, columns and the values column by column.
    Real(usize, usize, Vec<f64>),
    /// A complex double matrix: rows, columns, the real and the imaginary parts column by column.
    Complex(usize, usize, Vec<f64>, Vec<f64>),
    /// A char row.
    Text(String),
}

impl Value {
    /// A column of reals.
    pub fn column(v: Vec<f64>) -> Value {
        Value::Real(v.len(), 1, v)
    }
}

const MI_INT8: u32 = 1;
const MI_UINT16: u32 = 4;
const MI_INT32: u32 = 5;
const MI_UINT32: u32 = 6;
const MI_DOUBLE: u32 = 9;
const MI_MATRIX: u32 = 14;
const MX_CHAR: u32 = 4;
const MX_DOUBLE: u32 = 6;
const COMPLEX_FLAG: u32 = 0x0800;

/// One data element: its tag (type, byte count) and its bytes, padded to 8 bytes.
fn element(out: &mut Vec<u8>, kind: u32, data: &[u8]) {
    out.extend_from_slice(&kind.to_le_bytes());
    out.extend_from_slice(&(data.len() as u32).to_le_bytes());
    out.extend_from_slice(data);
    out.resize(out.len().next_multiple_of(8), 0);
}

fn doubles(v: &[f64]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_le_bytes()).collect()
}

/// A MAT level-5 file of `variables` (names: MATLAB identifiers of at most 63 characters), its header text
/// saying `description`. `Err` names a variable whose name MATLAB would refuse or whose values do not
/// fill its dimensions.
pub fn write(description: &str, variables: &[(&str, Value)]) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    let mut text: Vec<u8> =
        format!("MATLAB 5.0 MAT-file, {description}").bytes().filter(u8::is_ascii).take(116).collect();
    text.resize(116, b' ');
    out.extend_from_slice(&text);
    out.extend_from_slice(&[0; 8]);
    out.extend_from_slice(&0x0100u16.to_le_bytes());
    out.extend_from_slice(b"IM");
    for (name, value) in variables {
        let ok = name.len() <= 63
            && name.starts_with(|c: char| c.is_ascii_alphabetic())
            && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !ok {
            return Err(format!("`{name}` is not a MATLAB variable name"));
        }
        let (class, rows, cols) = match value {
            Value::Real(r, c, _) | Value::Complex(r, c, _, _) => (MX_DOUBLE, *r, *c),
            Value::Text(t) => (MX_CHAR, 1, t.encode_utf16().count()),
        };
        let filled = |n: usize| rows.checked_mul(cols) == Some(n);
        let fits = match value {
            Value::Real(_, _, v) => filled(v.len()),
            Value::Complex(_, _, re, im) => filled(re.len()) && filled(im.len()),
            Value::Text(_) => true,
        };
        let (Ok(r32), Ok(c32)) = (i32::try_from(rows), i32::try_from(cols)) else {
            return Err(format!("`{name}` is larger than a MAT file holds"));
        };
        if !fits {
            return Err(format!("`{name}`: its values do not fill {rows} × {cols}"));
        }
        let mut body = Vec::new();
        let flags = class | if matches!(value, Value::Complex(..)) { COMPLEX_FLAG } else { 0 };
        element(&mut body, MI_UINT32, &[flags.to_le_bytes(), [0; 4]].concat());
        element(&mut body, MI_INT32, &[r32.to_le_bytes(), c32.to_le_bytes()].concat());
        element(&mut body, MI_INT8, name.as_bytes());
        match value {
            Value::Real(_, _, v) => element(&mut body, MI_DOUBLE, &doubles(v)),
            Value::Complex(_, _, re, im) => {
                element(&mut body, MI_DOUBLE, &doubles(re));
                element(&mut body, MI_DOUBLE, &doubles(im));
            }
            Value::Text(t) => {
                let units: Vec<u8> = t.encode_utf16().flat_map(u16::to_le_bytes).collect();
                element(&mut body, MI_UINT16, &units);
            }
        }
        if u32::try_from(body.len()).is_err() {
            return Err(format!("`{name}` is larger than a MAT level-5 element holds (4 GiB)"));
        }
        element(&mut out, MI_MATRIX, &body);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// gearlab's own MAT reader takes what the writer writes (scipy.io.loadmat reads the modal reports'
    /// files in tests/uff.rs): names, classes, dimensions, values column by column.
    #[test]
    fn the_reader_reads_back_what_is_written() {
        let vars = [
            ("a", Value::Real(2, 3, vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.5])),
            ("z", Value::Complex(1, 2, vec![1.0, -2.0], vec![0.5, 3.0])),
            ("note", Value::Text("µ-test".into())),
        ];
        let b = write("test", &vars).unwrap();
        assert_eq!(b.len() % 8, 0);
        assert_eq!(&b[126..128], b"IM");
        let back = super::super::mat::read(std::path::Path::new("t.mat"), &b, 1000).unwrap();
        assert_eq!(back.len(), 3);
        assert_eq!((back[0].name.as_str(), back[0].class, back[0].dims), ("a", "double", (2, 3)));
        assert_eq!(back[0].data, vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.5]);
        assert!(back[1].complex && back[1].dims == (1, 2));
        assert_eq!((back[2].class, back[2].dims), ("char", (1, 6)));
    }

    #[test]
    fn bad_names_and_sizes_are_refused() {
        assert!(write("t", &[("1a", Value::column(vec![1.0]))]).unwrap_err().contains("`1a`"));
        assert!(write("t", &[("a b", Value::column(vec![1.0]))]).is_err());
        assert!(write("t", &[("a", Value::Real(2, 2, vec![1.0]))]).unwrap_err().contains("2 × 2"));
    }
}
