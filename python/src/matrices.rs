//! The model of a spec from Python: its matrices (the core's own assembly), its modes and receptances
//! (the core's own solvers), so a notebook's quick work gives the CLI's numbers.

use gearlab::error::{Error, Result};
use gearlab::model::train::{self, energy, TrainModel, TrainParams};
use gearlab::model::{modes, Frame, GearModel, GearParams, SecondOrder};
use gearlab::numerics::{Mat, C64};
use gearlab::spec::Plan;
use pyo3::prelude::*;

/// What the model is built from.
enum Plant {
    Gear(Box<GearModel>),
    Train(Box<TrainModel>, Box<TrainParams>),
    System(Box<SecondOrder>),
}

/// The assembled model of a spec: its speed-free parts and the equations at any speed.
#[pyclass(module = "gearlab._native")]
pub struct NativeModel {
    plant: Plant,
    /// (name, matrix) of every speed-free part.
    parts: Vec<(&'static str, Mat<f64>)>,
    labels: Vec<String>,
}

fn flat(m: &Mat<f64>) -> Vec<f64> {
    (0..m.nrows()).flat_map(|i| (0..m.ncols()).map(move |j| m[(i, j)])).collect()
}

fn frame_of(frame: &str) -> Result<Frame> {
    match frame {
        "fixed" => Ok(Frame::Fixed),
        "rotating" => Ok(Frame::Rotating),
        other => Err(Error::Usage(format!("frame `{other}`: the frames are `fixed` and `rotating`"))),
    }
}

/// The stiffness of the bearings and supports alone: the gear's with every mesh stiffness zero.
fn bearing_stiffness(g: &GearParams) -> Mat<f64> {
    let mut free = g.clone();
    free.sun_planet.k = 0.0;
    free.ring_planet.k = 0.0;
    gearlab::model::build(&free).k
}

/// A train's stiffness without its meshes: bearings, supports and shafts (every mesh stiffness zero).
fn train_bearing_stiffness(p: &TrainParams) -> Mat<f64> {
    let mut free = p.clone();
    for s in &mut free.stages {
        match &mut s.kind {
            train::StageKind::Planetary(st) => {
                st.gear.sun_planet.k = 0.0;
                st.gear.ring_planet.k = 0.0;
            }
            train::StageKind::Parallel(st) => st.mesh.k = 0.0,
        }
    }
    train::build(&free).model.k
}

fn gear_parts(m: &GearModel, k_bearing: Option<Mat<f64>>) -> Vec<(&'static str, Mat<f64>)> {
    let mut parts = vec![
        ("M", m.m.clone()),
        ("C", m.c.clone()),
        ("G", m.g.clone()),
        ("K", m.k.clone()),
        ("K_d", m.kd.clone()),
        ("K_omega", m.k_omega.clone()),
        ("K_preload", m.k_preload.clone()),
        ("K_h", m.kh.clone()),
    ];
    if let Some(kb) = k_bearing {
        let km = &m.k - &kb;
        parts.push(("K_bearing", kb));
        parts.push(("K_mesh", km));
    }
    parts
}

impl NativeModel {
    /// The model of a checked plan (a gear, a train or a `system:`; a signals-only spec has none).
    pub fn of(plan: &Plan) -> Result<NativeModel> {
        match &plan.plant {
            gearlab::plan::Plant::Gear(g) => {
                let m = gearlab::model::build(g);
                let labels = m.dofs.iter().map(|d| d.label()).collect();
                let parts = gear_parts(&m, Some(bearing_stiffness(g)));
                Ok(NativeModel { plant: Plant::Gear(Box::new(m)), parts, labels })
            }
            gearlab::plan::Plant::Train(p) => {
                let t = train::build(p);
                let labels = t.labels();
                let parts = gear_parts(&t.model, Some(train_bearing_stiffness(p)));
                Ok(NativeModel { plant: Plant::Train(Box::new(t), p.clone()), parts, labels })
            }
            gearlab::plan::Plant::System(s) => {
                let n = s.n();
                let parts = vec![
                    ("M", s.m.clone()),
                    ("C", s.c.clone()),
                    ("K", s.k.clone()),
                    ("K_h", s.kh.clone().unwrap_or_else(|| Mat::zeros(n, n))),
                ];
                let labels = (1..=n).map(|i| format!("q{i}")).collect();
                Ok(NativeModel { plant: Plant::System(Box::new(s.clone())), parts, labels })
            }
            gearlab::plan::Plant::None => Err(Error::Unsupported(
                "this spec has no model (no `gear:`, `train:` or `system:`): it analyses recordings only".into(),
            )),
        }
    }

    /// The equations of motion at `speed_rpm` (carrier speed of a gear, input speed of a train).
    fn equations(&self, speed_rpm: f64, frame: &str, coriolis: bool) -> Result<SecondOrder> {
        let omega = gearlab::num::rad_s(speed_rpm);
        match &self.plant {
            Plant::Gear(m) => Ok(m.system(frame_of(frame)?, omega, coriolis)),
            Plant::Train(t, _) => match frame {
                "rotating" => Ok(t.system(omega, coriolis)),
                _ => Err(Error::Unsupported(
                    "a train's equations are written with each planetary stage in its carrier's frame: `frame` is `rotating`".into(),
                )),
            },
            Plant::System(s) => Ok(s.as_ref().clone()),
        }
    }

    /// The gear model whose coordinates classify modes (a gear's, a train's); none for a `system:`.
    fn gear_model(&self) -> Option<&GearModel> {
        match &self.plant {
            Plant::Gear(m) => Some(m),
            Plant::Train(t, _) => Some(&t.model),
            Plant::System(_) => None,
        }
    }
}

/// Modes as Python takes them: frequencies (Hz), damping ratios, poles (re, im; rad/s), types, stages,
/// multiplicities, and the shapes (n × modes, interleaved re/im, row-major).
type ModesOut = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<String>, Vec<Option<String>>, Vec<usize>, Vec<f64>);

#[pymethods]
impl NativeModel {
    /// `gear`, `train` or `system`.
    fn kind(&self) -> &'static str {
        match self.plant {
            Plant::Gear(_) => "gear",
            Plant::Train(..) => "train",
            Plant::System(_) => "system",
        }
    }

    /// The coordinate labels, in matrix order.
    fn labels(&self) -> Vec<String> {
        self.labels.clone()
    }

    /// Every speed-free part: (name, values row-major).
    fn parts(&self) -> Vec<(String, Vec<f64>)> {
        self.parts.iter().map(|(n, m)| (n.to_string(), flat(m))).collect()
    }

    /// The equations at a speed: M, C, K and K_h, row-major.
    fn system(&self, speed_rpm: f64, frame: &str, coriolis: bool) -> PyResult<Vec<(String, Vec<f64>)>> {
        let s = self.equations(speed_rpm, frame, coriolis).map_err(crate::py_err)?;
        let n = s.n();
        let kh = s.kh.clone().unwrap_or_else(|| Mat::zeros(n, n));
        Ok([("M", &s.m), ("C", &s.c), ("K", &s.k), ("K_h", &kh)]
            .iter()
            .map(|(k, m)| (k.to_string(), flat(m)))
            .collect())
    }

    /// The modes at a speed, by the solver of the `modal` kind (and `train_modal` for a train).
    fn modes(&self, py: Python<'_>, speed_rpm: f64, frame: &str, coriolis: bool) -> PyResult<ModesOut> {
        let Some(model) = self.gear_model() else {
            return Err(crate::py_err(Error::Unsupported(
                "modes of a `system:` spec come from its `modal` analyses (a system has no gear coordinates to classify)".into(),
            )));
        };
        let sys = self.equations(speed_rpm, frame, coriolis).map_err(crate::py_err)?;
        let found = py
            .detach(|| modes::solve(model, &sys, modes::MULTIPLICITY_REL_TOL).map(|(m, _)| m))
            .map_err(crate::py_err)?;
        let n = sys.n();
        let (types, stages): (Vec<String>, Vec<Option<String>>) = found
            .iter()
            .map(|m| match &self.plant {
                Plant::Train(t, p) => {
                    let elements = energy::elements(t, p);
                    let sh = energy::shares(t, p, &elements, &m.shape);
                    let (kind, stage) = energy::classify(t, &sh, &m.shape);
                    (kind.name().to_string(), stage.map(|s| p.stages[s].name.clone()))
                }
                _ => (m.kind.name().to_string(), None),
            })
            .unzip();
        let mut shapes = Vec::with_capacity(2 * n * found.len());
        for i in 0..n {
            for m in &found {
                shapes.push(m.shape[i].re);
                shapes.push(m.shape[i].im);
            }
        }
        Ok((
            found.iter().map(|m| m.frequency_hz).collect(),
            found.iter().map(|m| m.damping_ratio).collect(),
            found.iter().map(|m| m.pole.re).collect(),
            found.iter().map(|m| m.pole.im).collect(),
            types,
            stages,
            found.iter().map(|m| m.multiplicity).collect(),
            shapes,
        ))
    }

    /// Receptances at a speed: for each frequency (Hz), the response of every coordinate to a unit force on
    /// each input coordinate; (frequency, coordinate, input) row-major, interleaved re/im.
    fn receptance(
        &self,
        py: Python<'_>,
        speed_rpm: f64,
        frame: &str,
        coriolis: bool,
        frequencies_hz: Vec<f64>,
        inputs: Vec<usize>,
    ) -> PyResult<Vec<f64>> {
        let sys = self.equations(speed_rpm, frame, coriolis).map_err(crate::py_err)?;
        let n = sys.n();
        if let Some(&bad) = inputs.iter().find(|&&j| j >= n) {
            return Err(crate::py_err(Error::Usage(format!(
                "input coordinate {bad}: the model has {n} (0 to {})",
                n - 1
            ))));
        }
        if let Some(f) = frequencies_hz.iter().find(|f| !f.is_finite() || **f < 0.0) {
            return Err(crate::py_err(Error::Usage(format!("frequency {f} Hz: frequencies are finite and ≥ 0"))));
        }
        let budget = frequencies_hz.len().saturating_mul(n).saturating_mul(inputs.len().max(1));
        if budget > 50_000_000 {
            return Err(crate::py_err(Error::Usage(format!(
                "{} frequencies × {n} coordinates × {} inputs is {budget} values, over the 50,000,000 a call may return",
                frequencies_hz.len(),
                inputs.len()
            ))));
        }
        py.detach(|| -> Result<Vec<f64>> {
            let mut out = Vec::with_capacity(2 * budget);
            for &f in &frequencies_hz {
                let cols = gearlab::numerics::receptance(&sys, f * std::f64::consts::TAU, &inputs)?;
                for i in 0..n {
                    for c in &cols {
                        let x: C64 = c[i];
                        out.push(x.re);
                        out.push(x.im);
                    }
                }
            }
            Ok(out)
        })
        .map_err(crate::py_err)
    }
}
