//! `kind: mac` — the modal assurance criterion of the model's modes with themselves at a set of sensor
//! coordinates (auto-MAC, beyond the thesis): MAC_ij = |φ_iᴴ W φ_j|² / ((φ_iᴴ W φ_i)(φ_jᴴ W φ_j)) over the
//! sensors, with W = I (the plain MAC a test uses) or the sensors' masses (`weighting: mass`; at every
//! coordinate the modes are mass-orthogonal, so that matrix is the identity). Two distinct modes whose MAC
//! at the sensors is near 1 look alike to them: a test with these sensors cannot tell them apart by shape,
//! and a mode with no motion at any sensor is not seen at all. The undamped fixed-frame modes of the gear
//! are used, rigid-body modes left out.

use crate::analysis::{Kind, Block, Cell, Column, Datum, RunCtx, Table, Tidy};
use crate::error::{Error, Result};
use crate::input::values::CoordSpec;
use crate::input::{CheckCtx, S};
use crate::model::{self, modes};
use crate::num;
use crate::numerics::C64;
use crate::plot::{MatrixPlot, Plot};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// One sensor: a coordinate of the model and, optionally, the channel name of the test.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Sensor {
    /// carrier, ring, sun, planet1, …
    #[serde(default)]
    pub body: Option<S<String>>,
    /// x, y, u (planets also radial, tangential).
    #[serde(default)]
    pub dir: Option<S<String>>,
    /// A DOF number, 1-based.
    #[serde(default)]
    pub dof: Option<S<usize>>,
    /// The test's channel name (e.g. `acc3`), shown beside the coordinate.
    #[serde(default)]
    pub channel: Option<String>,
}

impl Sensor {
    fn coord(&self) -> CoordSpec {
        CoordSpec { body: self.body.clone(), dir: self.dir.clone(), dof: self.dof.clone() }
    }
}

/// How the sensors' components are weighted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Weighting {
    /// The plain MAC (default).
    None,
    /// Each component by its coordinate's mass (the diagonal mass matrix at the sensors).
    Mass,
}

/// `mac` parameters.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// The sensor coordinates (default: every coordinate of the model).
    #[serde(default)]
    pub sensors: Option<S<Vec<Sensor>>>,
    /// `none` (default) or `mass`.
    #[serde(default)]
    pub weighting: Option<Weighting>,
    /// Distinct modes with a MAC at or above this look alike to the sensors (default 0.8).
    #[serde(default)]
    pub threshold: Option<S<f64>>,
    /// Only modes up to this frequency, Hz (default: all).
    #[serde(default)]
    pub max_frequency_hz: Option<S<f64>>,
}

impl Spec {
    fn threshold(&self) -> f64 {
        self.threshold.as_ref().map_or(0.8, |t| t.value)
    }
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let m = model::build(ctx.gear()?);
        if let Some(s) = &self.sensors {
            if s.value.is_empty() || s.value.len() > m.n() {
                return Err(ctx.error(s, "sensors", format!("must list 1 to {} sensor coordinates (the model's), got {}", m.n(), s.value.len()), None));
            }
            let mut seen = Vec::new();
            for (i, x) in s.value.iter().enumerate() {
                let (b, d) = x.coord().resolve(ctx, &m, &format!("sensors[{i}]"))?;
                if seen.contains(&(b, d)) {
                    let msg = format!("{} is listed twice", m.dofs[m.index(b, d).unwrap_or(0)].label());
                    let hint = Some("each sensor coordinate once: a second channel at the same place adds nothing to the MAC".to_string());
                    return Err(match (&x.body, &x.dof) {
                        (Some(at), _) => ctx.error(at, &format!("sensors[{i}]"), msg, hint),
                        (None, Some(at)) => ctx.error(at, &format!("sensors[{i}]"), msg, hint),
                        (None, None) => ctx.error(s, &format!("sensors[{i}]"), msg, hint),
                    });
                }
                seen.push((b, d));
            }
        }
        if let Some(t) = &self.threshold {
            if !(t.value > 0.0 && t.value <= 1.0) {
                return Err(ctx.error(t, "threshold", format!("must be a MAC between 0 and 1, got {}", t.value), None));
            }
        }
        if let Some(f) = &self.max_frequency_hz {
            if !(f.value.is_finite() && f.value > 0.0) {
                return Err(ctx.error(f, "max_frequency_hz", format!("must be a positive frequency in Hz, got {}", f.value), None));
            }
        }
        Ok(())
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let g = ctx.gear()?;
        let m = model::build(g);
        let idx: Vec<usize> = match &self.sensors {
            Some(s) => s.value.iter().filter_map(|x| x.coord().index(&m)).collect(),
            None => (0..m.n()).collect(),
        };
        let channels: Vec<Option<String>> = match &self.sensors {
            Some(s) => s.value.iter().map(|x| x.channel.clone()).collect(),
            None => vec![None; idx.len()],
        };
        let weighting = self.weighting.unwrap_or(Weighting::None);
        // The weight of every coordinate, and of the sensors' ones.
        let w_all: Vec<f64> = (0..m.n()).map(|i| if weighting == Weighting::Mass { m.m[(i, i)] } else { 1.0 }).collect();
        let w: Vec<f64> = idx.iter().map(|&i| w_all[i]).collect();
        let top = self.max_frequency_hz.as_ref().map_or(f64::INFINITY, |f| f.value);
        let all = crate::model::modes::undamped_modes(g)?;
        let fmax = all.iter().map(|md| md.frequency_hz).fold(0.0, f64::max);
        let kept: Vec<&modes::Mode> = all.iter().filter(|md| md.frequency_hz > 1e-6 * fmax.max(1.0) && md.frequency_hz <= top).collect();
        if kept.is_empty() {
            return Err(Error::InsufficientData("no elastic mode at or below max_frequency_hz".into()));
        }
        let at: Vec<Vec<C64>> = kept.iter().map(|md| idx.iter().map(|&i| md.shape[i]).collect()).collect();
        let matrix = crate::numerics::mac::mac_matrix(&at, &at, Some(&w));
        let size = |v: &[C64]| v.iter().zip(&w).map(|(c, w)| w * c.norm_sqr()).sum::<f64>().sqrt();
        let whole = |md: &modes::Mode| md.shape.iter().zip(&w_all).map(|(c, w)| w * c.norm_sqr()).sum::<f64>().sqrt();
        let seen: Vec<f64> = kept.iter().zip(&at).map(|(md, v)| size(v) / whole(md).max(1e-300)).collect();
        let thr = self.threshold();
        let alike: Vec<Alike> = matrix
            .iter()
            .enumerate()
            .flat_map(|(i, row)| row.iter().enumerate().skip(i + 1).filter(|(_, v)| **v >= thr).map(move |(j, v)| Alike { a: i + 1, b: j + 1, mac: *v }))
            .collect();
        let r = Results {
            weighting,
            sensors: idx.iter().zip(&channels).map(|(&i, c)| SensorResult { coordinate: m.dofs[i].label(), channel: c.clone() }).collect(),
            modes: kept.iter().zip(&seen).enumerate().map(|(k, (md, s))| ModeResult { mode: k + 1, frequency_hz: md.frequency_hz, kind: md.kind, seen: *s }).collect(),
            mac: matrix,
            threshold: thr,
            alike,
        };
        Ok(r)
    }
}

/// The auto-MAC of the model's modes at the sensors.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// How the components are weighted.
    pub weighting: Weighting,
    /// The sensor coordinates, in order.
    pub sensors: Vec<SensorResult>,
    /// The modes compared, in order of frequency.
    pub modes: Vec<ModeResult>,
    /// `mac[i][j]` of modes i + 1 and j + 1 at the sensors.
    pub mac: Vec<Vec<f64>>,
    /// The MAC at and above which two modes look alike.
    pub threshold: f64,
    /// The pairs of distinct modes that look alike at the sensors.
    pub alike: Vec<Alike>,
}

/// One sensor.
#[derive(Debug, Serialize, JsonSchema)]
pub struct SensorResult {
    /// The model coordinate.
    pub coordinate: String,
    /// The test's channel name.
    pub channel: Option<String>,
}

/// One mode.
#[derive(Debug, Serialize, JsonSchema)]
pub struct ModeResult {
    /// Its number among the compared modes.
    pub mode: usize,
    /// Undamped natural frequency, Hz.
    pub frequency_hz: f64,
    /// Its type.
    #[serde(rename = "type")]
    pub kind: modes::ModeType,
    /// The (weighted) size of its shape at the sensors over its size at every coordinate: 0 means the
    /// sensors do not see it.
    pub seen: f64,
}

/// Two modes that look alike.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Alike {
    /// The first mode.
    pub a: usize,
    /// The second.
    pub b: usize,
    /// Their MAC.
    pub mac: f64,
}

/// The text, the pairs that look alike, the matrix and its figure.
pub fn present(r: &Results) -> Vec<Block> {
    let sensors: Vec<String> = r.sensors.iter().map(|s| match &s.channel {
        Some(c) => format!("{} ({c})", s.coordinate),
        None => s.coordinate.clone(),
    }).collect();
    let unseen: Vec<String> = r.modes.iter().filter(|m| m.seen < 1e-9).map(|m| format!("{} ({} Hz)", m.mode, num::fixed(m.frequency_hz, 1))).collect();
    let mut text = format!(
        "Auto-MAC of the gear's {} undamped elastic modes at {} sensor coordinate{} ({}){}: MAC_ij = |φ_iᴴW φ_j|²/((φ_iᴴW φ_i)(φ_jᴴW φ_j)) over the sensors. Distinct modes with a MAC of {} or more look alike to these sensors: {}.",
        r.modes.len(),
        r.sensors.len(),
        if r.sensors.len() == 1 { "" } else { "s" },
        if sensors.len() <= 12 { sensors.join(", ") } else { format!("{}, …", sensors[..12].join(", ")) },
        match r.weighting { Weighting::Mass => ", each component weighted by its coordinate's mass (at every coordinate the modes are mass-orthogonal: the identity)", Weighting::None => "" },
        num::short(r.threshold),
        if r.alike.is_empty() { "no pair, so the sensors tell every mode apart by its shape".to_string() } else { format!("{} pair{}", r.alike.len(), if r.alike.len() == 1 { "" } else { "s" }) }
    );
    if !unseen.is_empty() {
        text.push_str(&format!(" Modes {} do not move any sensor: a test with these sensors cannot see them (their MAC is 0).", unseen.join(", ")));
    }
    let label = |k: usize| {
        let md = &r.modes[k - 1];
        format!("{} ({} Hz, {})", k, num::fixed(md.frequency_hz, 1), md.kind.name())
    };
    let mut blocks = vec![Block::Text(text)];
    if !r.alike.is_empty() {
        blocks.push(Block::Table(Table::new(
            format!("Pairs of distinct modes with a MAC of {} or more at the sensors", num::short(r.threshold)),
            vec![Column::keyed("Mode", "mode_a"), Column::keyed("Mode", "mode_b"), Column::keyed("MAC (–)", "mac")],
            r.alike.iter().map(|p| vec![Cell::text(label(p.a)), Cell::text(label(p.b)), Cell::fixed(p.mac, 3)]).collect(),
        )));
    }
    let mut columns = vec![Column::keyed("Mode", "mode"), Column::keyed("f (Hz)", "frequency_hz"), Column::keyed("Seen (–)", "seen")];
    columns.extend((1..=r.modes.len()).map(|j| Column::new(j.to_string())));
    let rows: Vec<Vec<Cell>> = r
        .modes
        .iter()
        .zip(&r.mac)
        .map(|(md, row)| {
            let mut cells = vec![Cell::text(format!("{} ({})", md.mode, md.kind.name())), Cell::fixed(md.frequency_hz, 1), Cell::fixed(md.seen, 3)];
            cells.extend(row.iter().map(|v| Cell::fixed(*v, 2)));
            cells
        })
        .collect();
    let tidy = Tidy {
        columns: ["mode_i", "mode_j", "mac"].map(String::from).to_vec(),
        rows: r.mac.iter().enumerate().flat_map(|(i, row)| row.iter().enumerate().map(move |(j, v)| vec![Datum::Num((i + 1) as f64), Datum::Num((j + 1) as f64), Datum::Num(*v)])).collect(),
    };
    blocks.push(Block::Table(Table::new("The auto-MAC matrix at the sensors (row mode i, column mode j) and how much of each mode the sensors see", columns, rows).with_tidy(tidy)));
    let names = super::common::frequency_labels(r.modes.iter().map(|md| md.frequency_hz));
    blocks.push(Block::Figures {
        caption: "Auto-MAC of the model's modes at the sensors (1 dark: alike; 0 light: orthogonal at the sensors), each mode labelled by its natural frequency (its number is in the table)".into(),
        plots: vec![Plot::Matrix(MatrixPlot {
            title: "Auto-MAC at the sensors".into(),
            x_label: "Model mode (Hz)".into(),
            y_label: "Model mode (Hz)".into(),
            columns: names.clone(),
            rows: names,
            values: r.mac.clone(),
            scale_label: "MAC".into(),
            marked: Vec::new(),
        })],
    });
    blocks
}
