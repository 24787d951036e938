//! The presentation vocabulary: what an analysis's `present` step builds from its typed result (text,
//! tables, figures, files) as plain data. Only [`crate::report`] turns blocks into markup and files.
//!
//! A table cell carries both what the page shows (rounded, with a "—" or a word for a missing value) and
//! the numbers behind it at full precision, so every table is also a tidy CSV: one value per cell, ASCII
//! snake_case headers with units, an empty cell for a missing value.

use crate::num;
use crate::plot::Plot;

/// One value of a table's data CSV.
#[derive(Debug, Clone, PartialEq)]
pub enum Datum {
    /// A number, written at full precision (shortest round-trip); a non-finite one is an empty cell.
    Num(f64),
    /// Text.
    Text(String),
    /// No value (an empty cell).
    Missing,
}

/// A table cell: the text shown and the value(s) written to the data CSV (one per data column of its
/// column).
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    /// What the page shows.
    pub text: String,
    /// What the data CSV holds.
    pub data: Vec<Datum>,
}

impl Cell {
    /// A number shown as `text`; a non-finite number shows "—" and is an empty data cell.
    pub fn num(v: f64, text: String) -> Cell {
        if v.is_finite() {
            Cell { text, data: vec![Datum::Num(v)] }
        } else {
            Cell::missing("—")
        }
    }
    /// A number with fixed decimals.
    pub fn fixed(v: f64, decimals: usize) -> Cell {
        Cell::num(v, num::fixed(v, decimals))
    }
    /// A number to `digits` significant figures.
    pub fn sig(v: f64, digits: usize) -> Cell {
        Cell::num(v, num::sig(v, digits))
    }
    /// A number with trailing zeros dropped.
    pub fn short(v: f64) -> Cell {
        Cell::num(v, num::short(v))
    }
    /// A count or an index.
    pub fn int(n: usize) -> Cell {
        Cell { text: n.to_string(), data: vec![Datum::Num(n as f64)] }
    }
    /// Text, the same on the page and in the data.
    pub fn text(s: impl Into<String>) -> Cell {
        let s = s.into();
        Cell { data: vec![Datum::Text(s.clone())], text: s }
    }
    /// No value: the page shows `shown` (e.g. "—", "divergent"), the data cell is empty.
    pub fn missing(shown: impl Into<String>) -> Cell {
        Cell { text: shown.into(), data: vec![Datum::Missing] }
    }
    /// Several numbers shown together (e.g. a complex pole "−0.02 ± 431i", a list "43.9, 162.9") and
    /// written one per data column of the cell's column.
    pub fn values(values: &[f64], text: String) -> Cell {
        Cell {
            text,
            data: values.iter().map(|&v| if v.is_finite() { Datum::Num(v) } else { Datum::Missing }).collect(),
        }
    }
    /// A boolean, shown as `yes`/`no` words of the caller's choice and written as `true`/`false`.
    pub fn flag(b: bool, yes: &str, no: &str) -> Cell {
        Cell { text: if b { yes } else { no }.into(), data: vec![Datum::Text(b.to_string())] }
    }
}

/// A table column: the header shown and the header(s) of its column(s) in the data CSV.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// The header shown, with its unit, e.g. "Frequency (Hz)".
    pub label: String,
    /// The data CSV's headers for it (ASCII snake_case with units, e.g. `frequency_hz`); one per value of
    /// its cells.
    pub keys: Vec<String>,
}

impl Column {
    /// A column whose data header is made from its label ("Frequency (Hz)" → `frequency_hz`).
    pub fn new(label: impl Into<String>) -> Column {
        let label = label.into();
        Column { keys: vec![num::snake(&label)], label }
    }
    /// A column with an explicit data header.
    pub fn keyed(label: impl Into<String>, key: &str) -> Column {
        Column { label: label.into(), keys: vec![key.into()] }
    }
    /// A column whose cells hold several values, one data column each (e.g. `pole_real_per_s`,
    /// `pole_imag_rad_s`).
    pub fn split(label: impl Into<String>, keys: &[&str]) -> Column {
        Column { label: label.into(), keys: keys.iter().map(|k| k.to_string()).collect() }
    }
}

impl From<&str> for Column {
    fn from(s: &str) -> Column {
        Column::new(s)
    }
}

impl From<String> for Column {
    fn from(s: String) -> Column {
        Column::new(s)
    }
}

/// A table's data in long (tidy) form where its display layout is not (e.g. one row per mode and speed
/// for a mode × speed table).
#[derive(Debug, Clone, PartialEq)]
pub struct Tidy {
    /// ASCII snake_case headers with units.
    pub columns: Vec<String>,
    /// One row per observation.
    pub rows: Vec<Vec<Datum>>,
}

/// A table: what the page shows and the numbers behind it.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Caption.
    pub caption: String,
    /// Columns.
    pub columns: Vec<Column>,
    /// Rows of cells.
    pub rows: Vec<Vec<Cell>>,
    /// The data CSV when it is not the cells' values column by column.
    pub tidy: Option<Tidy>,
}

impl Table {
    /// A table whose data CSV is its cells' values.
    pub fn new(caption: impl Into<String>, columns: Vec<Column>, rows: Vec<Vec<Cell>>) -> Table {
        Table { caption: caption.into(), columns, rows, tidy: None }
    }

    /// The same table with its data written in long form.
    pub fn with_tidy(mut self, tidy: Tidy) -> Table {
        self.tidy = Some(tidy);
        self
    }

    /// A two-column table of named quantities (`Quantity`, `Value` on the page): each item is (label shown,
    /// data name with its unit, value, text shown); the data CSV is `quantity,value`, one row per item.
    pub fn quantities(caption: impl Into<String>, items: Vec<(String, &str, f64, String)>) -> Table {
        let tidy = Tidy {
            columns: vec!["quantity".into(), "value".into()],
            rows: items.iter().map(|(_, k, v, _)| vec![Datum::Text(k.to_string()), Datum::Num(*v)]).collect(),
        };
        let rows = items.into_iter().map(|(l, _, v, t)| vec![Cell::text(l), Cell::num(v, t)]).collect();
        Table::new(caption, vec![Column::new("Quantity"), Column::new("Value")], rows).with_tidy(tidy)
    }

    /// The headers shown.
    pub fn labels(&self) -> Vec<String> {
        self.columns.iter().map(|c| c.label.clone()).collect()
    }

    /// The texts shown, row by row.
    pub fn texts(&self) -> Vec<Vec<String>> {
        self.rows.iter().map(|r| r.iter().map(|c| c.text.clone()).collect()).collect()
    }

    /// The data CSV: its headers and rows of values (a cell with fewer values than its column has data
    /// columns is padded with empty cells).
    pub fn data(&self) -> Tidy {
        if let Some(t) = &self.tidy {
            return t.clone();
        }
        let columns = self.columns.iter().flat_map(|c| c.keys.iter().cloned()).collect();
        let rows = self
            .rows
            .iter()
            .map(|r| {
                let mut out = Vec::new();
                for (j, col) in self.columns.iter().enumerate() {
                    let mut d = r.get(j).map(|c| c.data.clone()).unwrap_or_default();
                    d.resize(col.keys.len(), Datum::Missing);
                    out.extend(d);
                }
                out
            })
            .collect();
        Tidy { columns, rows }
    }

    /// The data CSV's text.
    pub fn csv(&self) -> String {
        self.data().csv()
    }
}

impl Tidy {
    /// The CSV text: numbers at full precision, an empty cell for a missing value.
    pub fn csv(&self) -> String {
        let mut out = self.columns.iter().map(|c| num::csv_cell(c)).collect::<Vec<_>>().join(",");
        out.push('\n');
        for r in &self.rows {
            out.push_str(&r.iter().map(datum_cell).collect::<Vec<_>>().join(","));
            out.push('\n');
        }
        out
    }
}

fn datum_cell(d: &Datum) -> String {
    match d {
        Datum::Num(x) => num::data_cell(*x),
        Datum::Text(s) => num::csv_cell(s),
        Datum::Missing => String::new(),
    }
}

/// A presentation block of an analysis's section, in display order.
#[derive(Debug, Clone)]
pub enum Block {
    /// A paragraph of plain text.
    Text(String),
    /// A table.
    Table(Table),
    /// A file written beside the report (e.g. a simulated recording), linked from it.
    File {
        /// File name inside the analysis's folder `files/<id>/`.
        path: String,
        /// What it is.
        caption: String,
        /// Contents.
        contents: Vec<u8>,
    },
    /// A group of figures shown side by side, with one caption.
    Figures {
        /// Caption of the group.
        caption: String,
        /// The plots.
        plots: Vec<Plot>,
    },
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_writes_full_precision_one_value_per_cell() {
        let t = Table::new(
            "t",
            vec![
                Column::new("Frequency (Hz)"),
                Column::split("Pole (1/s)", &["pole_re_per_s", "pole_im_rad_s"]),
                "Type".into(),
            ],
            vec![
                vec![
                    Cell::fixed(1.0 / 3.0, 2),
                    Cell::values(&[-0.5, 431.25], "−0.5 ± 431i".into()),
                    Cell::text("planet, radial"),
                ],
                vec![Cell::fixed(f64::NAN, 2), Cell::missing("divergent"), Cell::text("=cmd")],
            ],
        );
        assert_eq!(t.texts()[0][0], "0.33");
        assert_eq!(t.texts()[1][0], "—");
        assert_eq!(
            t.csv(),
            "frequency_hz,pole_re_per_s,pole_im_rad_s,type\n0.3333333333333333,-0.5,431.25,\"planet, radial\"\n,,,'=cmd\n"
        );
    }
}
