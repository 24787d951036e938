//! Numbers as files store them: integers of 1 to 8 bytes, signed or not, and IEEE floats of 4 or 8 bytes,
//! in either byte order. One decoder for the MAT, HDF5 and TDMS readers.

/// A stored number's kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Stored {
    /// An integer of `size` bytes.
    Int { size: usize, signed: bool },
    /// An IEEE float of 4 or 8 bytes.
    Float { size: usize },
}

impl Stored {
    /// Its size in bytes.
    pub(crate) fn size(self) -> usize {
        match self {
            Stored::Int { size, .. } | Stored::Float { size } => size,
        }
    }
}

/// The value of one stored number from its `kind.size()` bytes `b`, big-endian where `big`.
pub(crate) fn value(kind: Stored, b: &[u8], big: bool) -> f64 {
    let n = kind.size().min(8).min(b.len());
    let mut a = [0u8; 8];
    a[..n].copy_from_slice(&b[..n]);
    if big {
        a[..n].reverse();
    }
    let u = u64::from_le_bytes(a);
    match kind {
        Stored::Float { size: 4 } => f32::from_bits(u as u32) as f64,
        Stored::Float { .. } => f64::from_bits(u),
        Stored::Int { signed: true, .. } if n < 8 => ((u << (64 - 8 * n)) as i64 >> (64 - 8 * n)) as f64,
        Stored::Int { signed: true, .. } => u as i64 as f64,
        Stored::Int { signed: false, .. } => u as f64,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_decodes_in_both_byte_orders() {
        let i = |size, signed| Stored::Int { size, signed };
        assert_eq!(value(i(1, true), &[0xff], false), -1.0);
        assert_eq!(value(i(1, false), &[0xff], false), 255.0);
        assert_eq!(value(i(2, true), &(-300i16).to_be_bytes(), true), -300.0);
        assert_eq!(value(i(4, false), &4_000_000_000u32.to_le_bytes(), false), 4e9);
        assert_eq!(value(i(8, true), &(-5i64).to_be_bytes(), true), -5.0);
        assert_eq!(value(Stored::Float { size: 4 }, &1.5f32.to_be_bytes(), true), 1.5);
        assert_eq!(value(Stored::Float { size: 8 }, &(-0.1f64).to_le_bytes(), false), -0.1);
    }
}
