//! The function types of dataset 58 by name, for messages that say what a file holds.

use super::Function;

/// What a function type of dataset 58 (record 6, field 1) is, as the UFF documentation names them.
pub fn function_type_name(t: i32) -> &'static str {
    const NAMES: [&str; 28] = [
        "general or unknown",
        "time response",
        "auto spectrum",
        "cross spectrum",
        "frequency response function",
        "transmissibility",
        "coherence",
        "auto correlation",
        "cross correlation",
        "power spectral density",
        "energy spectral density",
        "probability density function",
        "spectrum",
        "cumulative frequency distribution",
        "peaks valley",
        "stress/cycles",
        "strain/cycles",
        "orbit",
        "mode indicator function",
        "force pattern",
        "partial power",
        "partial coherence",
        "eigenvalue",
        "eigenvector",
        "shock response spectrum",
        "finite impulse response filter",
        "multiple coherence",
        "order function",
    ];
    usize::try_from(t).ok().and_then(|k| NAMES.get(k)).copied().unwrap_or("of an unknown type")
}

/// What the functions of a file are, for messages: `2 time responses (type 1), 1 coherence (type 6)`.
pub fn function_types(all: &[Function]) -> String {
    let mut counts: std::collections::BTreeMap<i32, usize> = Default::default();
    for f in all {
        *counts.entry(f.function_type).or_default() += 1;
    }
    let parts: Vec<String> =
        counts.iter().map(|(t, n)| format!("{n} × {} (type {t})", function_type_name(*t))).collect();
    if parts.is_empty() {
        "no dataset 58".into()
    } else {
        parts.join(", ")
    }
}
