//! The text encodings of UFF files: UTF-8, or Windows-1252 where the bytes are not UTF-8 (what Windows
//! acquisition software writes: a `²`, `µ` or `°` in a unit label, a `–` or `’` in an ID line). Windows-1252
//! is Latin-1 (ISO 8859-1) with printable characters at 0x80–0x9F; its five unassigned bytes there (0x81,
//! 0x8D, 0x8F, 0x90, 0x9D) are read as the C1 characters of the same number, as the WHATWG encoding
//! standard does, so every byte is one character and every file is written back byte for byte. And what a
//! read dataset 58 keeps of its records to write them back.

use super::{AxisInfo, Function};
use std::borrow::Cow;

/// A UFF file's text encoding.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Encoding {
    /// UTF-8 (ASCII included).
    #[default]
    Utf8,
    /// Windows-1252 (Latin-1 with 0x80–0x9F printable), one byte a character.
    Windows1252,
}

/// The characters of bytes 0x80–0x9F in Windows-1252.
const HIGH: [char; 32] = [
    '€', '\u{81}', '‚', 'ƒ', '„', '…', '†', '‡', 'ˆ', '‰', 'Š', '‹', 'Œ', '\u{8d}', 'Ž', '\u{8f}', '\u{90}', '‘', '’',
    '“', '”', '•', '–', '—', '˜', '™', 'š', '›', 'œ', '\u{9d}', 'ž', 'Ÿ',
];

/// The text of `b`: UTF-8 where the bytes are UTF-8, else Windows-1252, with the encoding found.
pub fn decode(b: &[u8]) -> (Cow<'_, str>, Encoding) {
    match std::str::from_utf8(b) {
        Ok(t) => (Cow::Borrowed(t), Encoding::Utf8),
        Err(_) => {
            let t =
                b.iter().map(|&c| if (0x80..0xA0).contains(&c) { HIGH[usize::from(c - 0x80)] } else { char::from(c) });
            (Cow::Owned(t.collect()), Encoding::Windows1252)
        }
    }
}

/// The bytes of `s` in `encoding`; `None` where a character has no Windows-1252 byte.
pub fn encode(s: &str, encoding: Encoding) -> Option<Vec<u8>> {
    match encoding {
        Encoding::Utf8 => Some(s.as_bytes().to_vec()),
        Encoding::Windows1252 => s
            .chars()
            .map(|c| match u32::from(c) {
                v @ (0..0x80 | 0xA0..0x100) => u8::try_from(v).ok(),
                _ => HIGH.iter().position(|&h| h == c).and_then(|k| u8::try_from(0x80 + k).ok()),
            })
            .collect(),
    }
}

/// A read dataset 58's text records 1–11 as the file holds them, with the file's encoding and the fields
/// they were read as: written again, a function whose fields still are these gives its records back
/// byte for byte (record 7, which describes the values, is written from them).
#[derive(Debug, Clone, PartialEq)]
pub struct Verbatim {
    /// Records 1–11, each line without its end.
    pub records: Vec<String>,
    /// The file's encoding.
    pub encoding: Encoding,
    /// ID lines, function type, response, reference and axes as read from the records.
    pub fields: Header58,
}

/// What records 1–11 of a dataset 58 say besides the values: ID lines, function type, response,
/// reference and axes.
#[derive(Debug, Clone, PartialEq)]
pub struct Header58 {
    /// ID lines 1–5.
    pub id: [String; 5],
    /// Function type.
    pub function_type: i32,
    /// Response entity, node, direction.
    pub response: (String, i64, i32),
    /// Reference entity, node, direction.
    pub reference: (String, i64, i32),
    /// Abscissa, numerator, denominator and z axes.
    pub axes: [AxisInfo; 4],
}

impl Function {
    /// Its header fields.
    pub fn header58(&self) -> Header58 {
        Header58 {
            id: self.id.clone(),
            function_type: self.function_type,
            response: self.response.clone(),
            reference: self.reference.clone(),
            axes: self.axes.clone(),
        }
    }

    /// The same function, its verbatim records marked as of the file's `encoding`.
    pub(super) fn in_encoding(mut self, encoding: Encoding) -> Function {
        if let Some(v) = &mut self.verbatim {
            v.encoding = encoding;
        }
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_byte_round_trips_and_the_high_ones_are_windows_1252() {
        let all: Vec<u8> = (0x20..=0xFF).collect();
        let (t, e) = decode(&all);
        assert_eq!(e, Encoding::Windows1252);
        assert_eq!(t.chars().count(), all.len());
        assert_eq!(encode(&t, e).unwrap(), all);
        let (t, _) = decode(&[0x80, 0x96, 0x92, 0xB5, 0xB2, 0xB0, 0x81]);
        assert_eq!(t, "€–’µ²°\u{81}");
        assert_eq!(decode("µm/s²".as_bytes()), (Cow::Borrowed("µm/s²"), Encoding::Utf8));
        assert_eq!(encode("m·s⁻²", Encoding::Windows1252), None);
    }
}
