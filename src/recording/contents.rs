//! One dataset, channel or variable of a file as `gearlab inspect` lists it (shared by the format's
//! header readers and [`super::inspect`]).

use serde::Serialize;

/// One dataset, channel or variable.
#[derive(Debug, Clone, Default, Serialize, PartialEq)]
pub struct Entry {
    /// Its name (a UFF ID line 1, a TDMS `group/channel`, a MAT variable, a CSV column).
    pub name: String,
    /// What it is: `time response (type 1)`, `int16 samples`, `double matrix`, …
    pub kind: String,
    /// Values (samples, spectral lines, nodes, elements).
    pub length: u64,
    /// Sample rate, Hz, where it is even and stated.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rate_hz: Option<f64>,
    /// The abscissa's meaning, unit and step (UFF).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub abscissa: Option<String>,
    /// The values' unit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub units: Option<String>,
    /// The response (UFF: name, node, direction).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub response: Option<String>,
    /// The reference (UFF: name, node, direction).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reference: Option<String>,
    /// How the values are stored (`real double`, `int16`, `4 complex values a node`, dimensions).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub value_type: Option<String>,
}
