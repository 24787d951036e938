//! `modal_identification`'s identified modes against the model's and out to test software (thesis 5.2;
//! the correlation step of a modal test): the cross-MAC of the identified with the model's modes at the
//! channels' coordinates, paired by the largest total MAC (the Hungarian assignment) within a frequency
//! window; the auto-MAC of the model's and of the identified modes at the same coordinates; the COMAC of
//! the pairs at each coordinate; and the identified modes on the gear's geometry as UFF 55, the synthesised
//! FRFs as UFF 58.

use crate::analysis::{Block, Cell, Column, Datum, Table, Tidy};
use crate::error::Result;
use crate::model;
use crate::num;
use crate::numerics::mac::{comac, mac_matrix, pair_by_mac};
use crate::numerics::C64;
use crate::plot::{MatrixPlot, Plot};
use schemars::JsonSchema;
use serde::Serialize;

/// One identified mode.
#[derive(Debug, Serialize, JsonSchema)]
pub struct IdentifiedMode {
    /// Mode number (ascending frequency).
    pub mode: usize,
    /// Natural frequency |λ|/2π, Hz.
    pub frequency_hz: f64,
    /// Damping ratio −Re λ/|λ|.
    pub damping_ratio: f64,
    /// The pole λ [Re, Im], rad/s.
    pub pole: [f64; 2],
    /// The model order it was taken at.
    pub order: usize,
    /// Successive orders over which it is stable.
    pub stable_orders: usize,
    /// The participation vector, one complex entry [Re, Im] per reference (unit norm).
    pub participation: Vec<[f64; 2]>,
    /// The mode shape: the residues at the channels (with several references, projected on the
    /// participation vector), scaled so that the largest entry is 1.
    pub shape: Vec<ShapeEntry>,
    /// Modal phase collinearity (1: a real, normal mode; 0: fully complex); its complement 1 − MPC is the
    /// modal complexity factor.
    pub mpc: f64,
    /// Mean phase deviation of the shape's components from their best straight line, degrees (0: a real,
    /// normal mode; Reynders et al. 2012).
    pub mpd_deg: f64,
    /// The residues of each FRF (channel-major, then reference) [Re, Im], m/N·s⁻¹.
    pub residues: Vec<[f64; 2]>,
}

/// A mode shape's entry at one channel.
#[derive(Debug, Serialize, JsonSchema)]
pub struct ShapeEntry {
    /// The channel.
    pub channel: String,
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

/// The LSFD fit of one FRF.
#[derive(Debug, Serialize, JsonSchema)]
pub struct ChannelFit {
    /// The response channel.
    pub channel: String,
    /// The reference.
    pub reference: String,
    /// The model coordinate it measures, if given.
    pub coordinate: Option<String>,
    /// The lower residual LR of the term LR/(iω)², N⁻¹·m·s⁻² (the modes below the band, rigid-body ones).
    pub lower_residual: f64,
    /// The upper residual UR (the modes above the band), m/N.
    pub upper_residual: f64,
    /// ‖synthesised − measured‖ / ‖measured‖ over the band, %.
    pub fit_error_percent: f64,
    /// Measured magnitude, dB re 1 m/N.
    pub measured_db: Vec<f64>,
    /// Synthesised magnitude, dB re 1 m/N.
    pub synthesised_db: Vec<f64>,
    /// Measured phase, degrees.
    pub measured_phase_deg: Vec<f64>,
    /// Synthesised phase, degrees.
    pub synthesised_phase_deg: Vec<f64>,
}

/// The identified modes against the model's undamped modes in the band.
#[derive(Debug, Serialize, JsonSchema)]
pub struct ModelComparison {
    /// The channels' model coordinates.
    pub coordinates: Vec<String>,
    /// The model's elastic modes in the band.
    pub model_modes: Vec<ModelMode>,
    /// MAC[identified][model] at the channels.
    pub mac: Vec<Vec<f64>>,
    /// The auto-MAC of the model modes at the channels (which model modes the sensors can tell apart).
    pub auto_mac: Vec<Vec<f64>>,
    /// The auto-MAC of the identified modes (distinct modes that look alike at the channels: too few
    /// channels, or a spurious mode).
    pub identified_auto_mac: Vec<Vec<f64>>,
    /// The COMAC of the pairs at each coordinate (in `coordinates`' order; empty without a pair).
    pub comac: Vec<f64>,
    /// The MAC threshold of a pair.
    pub threshold: f64,
    /// The largest relative frequency difference of a pair.
    pub frequency_window: f64,
    /// The pairs by MAC (the largest total MAC, each mode once, at or above the threshold).
    pub pairs: Vec<MacPair>,
    /// The planets' angles, degrees (the geometry of the modes file).
    pub planet_angles_deg: Vec<f64>,
    /// The radii of the geometry of the modes file.
    pub radii: crate::model::geometry::Radii,
}

/// A model mode.
#[derive(Debug, Serialize, JsonSchema)]
pub struct ModelMode {
    /// Mode number among the model's elastic modes in the band.
    pub mode: usize,
    /// Natural frequency (undamped, fixed frame), Hz.
    pub frequency_hz: f64,
    /// Its type.
    #[serde(rename = "type")]
    pub kind: crate::model::modes::ModeType,
}

/// An identified mode paired with a model mode.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct MacPair {
    /// Identified mode number.
    pub identified: usize,
    /// Model mode number (in `model_modes`).
    pub model: usize,
    /// Their MAC.
    pub mac: f64,
    /// Identified frequency, Hz.
    pub identified_hz: f64,
    /// Model frequency, Hz.
    pub model_hz: f64,
    /// (model − identified)/identified, %.
    pub difference_percent: f64,
}

fn shapes(modes: &[IdentifiedMode]) -> Vec<Vec<C64>> {
    modes.iter().map(|md| md.shape.iter().map(|s| C64::new(s.re, s.im)).collect()).collect()
}

/// The MAC of the identified modes with the model's elastic modes in `band` (Hz) at the channels'
/// coordinates `idx` (DOF indices of the gear's model), pairs within `pairing` = (least MAC, largest
/// relative frequency difference).
pub(super) fn compare(g: &crate::model::GearParams, idx: &[usize], band: [f64; 2], pairing: (f64, f64), modes: &[IdentifiedMode]) -> Result<ModelComparison> {
    let gm = model::build(g);
    let [lo, hi] = band;
    let (thr, window) = pairing;
    let all = crate::model::modes::undamped_modes(g)?;
    let fmax = all.iter().map(|md| md.frequency_hz).fold(0.0, f64::max);
    let kept: Vec<&crate::model::modes::Mode> = all.iter().filter(|md| md.frequency_hz > 1e-6 * fmax.max(1.0) && md.frequency_hz >= lo && md.frequency_hz <= hi).collect();
    let w = vec![1.0; idx.len()];
    let model_at: Vec<Vec<C64>> = kept.iter().map(|md| idx.iter().map(|&i| md.shape[i]).collect()).collect();
    let ident = shapes(modes);
    let mac = mac_matrix(&ident, &model_at, Some(&w));
    let pairs: Vec<MacPair> = pair_by_mac(&mac, thr, |i, j| (kept[j].frequency_hz - modes[i].frequency_hz).abs() <= window * modes[i].frequency_hz)
        .into_iter()
        .map(|(i, j, v)| {
            let (fi, fm) = (modes[i].frequency_hz, kept[j].frequency_hz);
            MacPair { identified: i + 1, model: j + 1, mac: v, identified_hz: fi, model_hz: fm, difference_percent: 100.0 * (fm - fi) / fi }
        })
        .collect();
    let (pa, pb): (Vec<Vec<C64>>, Vec<Vec<C64>>) = pairs.iter().map(|p| (ident[p.identified - 1].clone(), model_at[p.model - 1].clone())).unzip();
    Ok(ModelComparison {
        coordinates: idx.iter().map(|&i| gm.dofs[i].label()).collect(),
        model_modes: kept.iter().enumerate().map(|(k, md)| ModelMode { mode: k + 1, frequency_hz: md.frequency_hz, kind: md.kind }).collect(),
        auto_mac: mac_matrix(&model_at, &model_at, Some(&w)),
        identified_auto_mac: mac_matrix(&ident, &ident, Some(&w)),
        comac: if pairs.is_empty() { Vec::new() } else { comac(&pa, &pb) },
        mac,
        threshold: thr,
        frequency_window: window,
        pairs,
        planet_angles_deg: gm.psi.iter().map(|p| p.to_degrees()).collect(),
        radii: crate::model::geometry::radii(g),
    })
}

/// The comparison's text, MAC and COMAC tables and the heat maps (pairs outlined).
pub(super) fn present(modes: &[IdentifiedMode], cmp: &ModelComparison) -> Vec<Block> {
    let text = format!(
        "Against the model: the {} undamped elastic modes of the gear in the band at the channels' coordinates ({}). {} of the {} identified modes pair with a model mode at a MAC of {} or more and a frequency within {} % (the pairing with the largest total MAC, each mode once){}.",
        cmp.model_modes.len(),
        cmp.coordinates.join(", "),
        cmp.pairs.len(),
        modes.len(),
        num::short(cmp.threshold),
        num::short(100.0 * cmp.frequency_window),
        if cmp.pairs.is_empty() { String::new() } else { format!("; their frequencies differ by {} % at most", num::fixed(cmp.pairs.iter().map(|p| p.difference_percent.abs()).fold(0.0, f64::max), 2)) }
    );
    let mut blocks = vec![Block::Text(text)];
    let id_names: Vec<String> = modes.iter().map(|md| format!("{} ({} Hz)", md.mode, num::fixed(md.frequency_hz, 1))).collect();
    let tidy = Tidy {
        columns: ["identified_mode", "model_mode", "mac"].map(String::from).to_vec(),
        rows: cmp.mac.iter().enumerate().flat_map(|(i, row)| row.iter().enumerate().map(move |(j, v)| vec![Datum::Num((i + 1) as f64), Datum::Num((j + 1) as f64), Datum::Num(*v)])).collect(),
    };
    let mut cols = vec![Column::keyed("Identified", "identified_mode")];
    cols.extend(cmp.model_modes.iter().map(|md| Column::new(md.mode.to_string())));
    let rows: Vec<Vec<Cell>> = cmp.mac.iter().zip(&id_names).map(|(row, n)| std::iter::once(Cell::text(n.clone())).chain(row.iter().map(|v| Cell::fixed(*v, 2))).collect()).collect();
    blocks.push(Block::Table(Table::new("MAC of the identified modes (rows) with the model's (columns) at the channels", cols, rows).with_tidy(tidy)));
    if !cmp.comac.is_empty() {
        blocks.push(Block::Table(Table::new(
            format!("COMAC of the {} pairs at each coordinate (each shape at unit norm; low where the test and the model disagree at that coordinate: a sensor's direction, sign or calibration)", cmp.pairs.len()),
            vec![Column::keyed("Coordinate", "coordinate"), Column::keyed("COMAC (–)", "comac")],
            cmp.coordinates.iter().zip(&cmp.comac).map(|(c, v)| vec![Cell::text(c.clone()), Cell::fixed(*v, 3)]).collect(),
        )));
    }
    let (short, identified) = (super::common::frequency_labels(cmp.model_modes.iter().map(|md| md.frequency_hz)), super::common::frequency_labels(modes.iter().map(|md| md.frequency_hz)));
    let matrix = |title: &str, x: &str, y: &str, columns: &[String], rows: &[String], values: &[Vec<f64>], marked: Vec<(usize, usize)>| {
        Plot::Matrix(MatrixPlot { title: title.into(), x_label: x.into(), y_label: y.into(), columns: columns.to_vec(), rows: rows.to_vec(), values: values.to_vec(), scale_label: "MAC".into(), marked })
    };
    blocks.push(Block::Figures {
        caption: "MAC of the identified with the model's modes (the pairs outlined in vermilion), the auto-MAC of the model's modes at the same coordinates (which model modes these channels can tell apart) and of the identified modes (identified modes that look alike), each mode labelled by its natural frequency; 1 dark, 0 light".into(),
        plots: vec![
            matrix("Identified against model modes", "Model mode (Hz)", "Identified mode (Hz)", &short, &identified, &cmp.mac, cmp.pairs.iter().map(|p| (p.identified - 1, p.model - 1)).collect()),
            matrix("Auto-MAC of the model at the channels", "Model mode (Hz)", "Model mode (Hz)", &short, &short, &cmp.auto_mac, Vec::new()),
            matrix("Auto-MAC of the identified modes", "Identified mode (Hz)", "Identified mode (Hz)", &identified, &identified, &cmp.identified_auto_mac, Vec::new()),
        ],
    });
    blocks
}

/// The identified modes on the gear's geometry (UFF 2420, 2411, 82 and 55: complex modes with their poles,
/// unmeasured coordinates zero) and the synthesised FRFs (UFF 58), for test software.
pub(super) fn files(modes: &[IdentifiedMode], model: Option<&ModelComparison>, channels: &[ChannelFit], frequencies_hz: &[f64]) -> Vec<Block> {
    use crate::analysis::common::geometry::{bodies, modes_mat, modes_uff, radii_text};
    let mut out = Vec::new();
    if let Some(cmp) = model.filter(|_| !modes.is_empty()) {
        let ring = cmp.coordinates.iter().any(|c| c.starts_with("ring.")) || cmp.model_modes.is_empty();
        let list: Vec<_> = modes.iter().zip(shapes(modes)).map(|(md, shape)| (md.mode, md.frequency_hz, md.damping_ratio, Some(C64::new(md.pole[0], md.pole[1])), shape)).collect();
        let geometry = bodies(&cmp.planet_angles_deg, &cmp.radii, ring);
        out.push(Block::File {
            path: "identified-modes.uff".into(),
            caption: format!("The identified modes on the gear's geometry (UFF 2420, 2411, 82 as beside the model's modes; {}) as complex UFF 55 nodal translations with their poles, the unmeasured coordinates zero, for test software to animate", radii_text(&cmp.radii)),
            contents: modes_uff("gearlab identified modes", &geometry, &cmp.coordinates, &list).into_bytes(),
        });
        out.push(Block::File {
            path: "identified-modes.mat".into(),
            caption: "The same geometry and identified modes for MATLAB (MAT level 5: load identified-modes.mat in MATLAB): node, node_xyz (m), trace_lines, dof_node and dof_dir, mode, frequency_hz, damping_ratio, pole (rad/s) and shapes (complex nodal translations, a column a mode)".into(),
            contents: modes_mat("gearlab identified modes", &geometry, &cmp.coordinates, &list),
        });
    }
    let functions: Vec<crate::recording::uff::Function> = channels
        .iter()
        .map(|c| {
            let y: Vec<C64> = c.synthesised_db.iter().zip(&c.synthesised_phase_deg).map(|(db, ph)| C64::from_polar(10f64.powf(db / 20.0), ph.to_radians())).collect();
            let response = c.coordinate.as_deref().map_or((c.channel.chars().take(10).collect(), 0, 0), crate::recording::uff::gear_dof);
            crate::recording::uff::Function::frf(format!("{} / {}", c.channel, c.reference), "gearlab synthesised receptance", response, (c.reference.chars().take(10).collect(), 0, 0), frequencies_hz.to_vec(), y, 8)
        })
        .collect();
    if !functions.is_empty() {
        out.push(Block::File {
            path: "synthesised-frfs.uff".into(),
            caption: "The FRFs synthesised from the identified poles, residues and residuals as UFF 58 receptances (m/N), one function per channel and reference".into(),
            contents: crate::recording::uff::write(&functions).into_bytes(),
        });
    }
    out
}
