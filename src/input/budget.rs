//! The work budget. Every analysis states at `check` what it will cost — memory in bytes and work in
//! floating-point operations, estimated from the spec and the model's size — and a spec over the budget is
//! a located error naming the option that drives the cost, before anything is allocated. The budget is
//! `limits:` in the spec (or `--max-memory` on the command line) over documented defaults.

use super::{CheckCtx, Source, S};
use crate::error::{Pos, Result};
use serde::Deserialize;

/// Default memory budget of one analysis, MiB: a run stays well inside a 2 GiB address space.
pub const DEFAULT_MEMORY_MIB: f64 = 1024.0;
/// Default work budget of one analysis, G floating-point operations (a few minutes on 2 cores).
pub const DEFAULT_WORK_GFLOP: f64 = 3000.0;
/// Default largest data file (recording, FRF), MiB.
pub const DEFAULT_FILE_MIB: f64 = 2048.0;
/// The longest line a text data file may have, bytes.
pub use crate::recording::MAX_LINE_BYTES;
/// The largest spec file, bytes.
pub const MAX_SPEC_BYTES: u64 = 16 << 20;

/// `limits:` in a spec: raise (or lower) the budget for those who mean it.
#[derive(Debug, Default, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LimitsSpec {
    /// Memory budget of one analysis, MiB (default 1024).
    #[serde(default)]
    pub memory_mib: Option<S<f64>>,
    /// Work budget of one analysis, G floating-point operations (default 3000).
    #[serde(default)]
    pub work_gflop: Option<S<f64>>,
    /// Largest data file read, MiB (default 2048).
    #[serde(default)]
    pub file_mib: Option<S<f64>>,
}

/// The budget in force.
#[derive(Debug, Clone, Copy)]
pub struct Limits {
    /// Bytes one analysis may hold.
    pub memory_bytes: f64,
    /// Floating-point operations one analysis may do.
    pub flops: f64,
    /// Bytes of the largest data file.
    pub file_bytes: u64,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            memory_bytes: DEFAULT_MEMORY_MIB * MIB,
            flops: DEFAULT_WORK_GFLOP * 1e9,
            file_bytes: (DEFAULT_FILE_MIB * MIB) as u64,
        }
    }
}

const MIB: f64 = 1024.0 * 1024.0;

impl LimitsSpec {
    /// The budget: the spec's values over the defaults, `max_memory_mib` (the command line) over both.
    pub fn check(&self, src: &Source, max_memory_mib: Option<f64>) -> Result<Limits> {
        let mut l = Limits::default();
        let read = |v: &Option<S<f64>>, field: &str| -> Result<Option<f64>> {
            match v {
                None => Ok(None),
                Some(s) if s.value.is_finite() && s.value > 0.0 && s.value <= 1e9 => Ok(Some(s.value)),
                Some(s) => Err(src.error(
                    s,
                    format!("limits.{field}"),
                    format!("must be a positive number up to 1e9, got {}", s.value),
                    None,
                )),
            }
        };
        if let Some(m) = read(&self.memory_mib, "memory_mib")? {
            l.memory_bytes = m * MIB;
        }
        if let Some(w) = read(&self.work_gflop, "work_gflop")? {
            l.flops = w * 1e9;
        }
        if let Some(f) = read(&self.file_mib, "file_mib")? {
            l.file_bytes = (f * MIB) as u64;
        }
        if let Some(m) = max_memory_mib {
            l.memory_bytes = m * MIB;
        }
        Ok(l)
    }
}

/// What an analysis will cost, and which option drives it.
#[derive(Debug, Clone, Default)]
pub struct Cost {
    /// Bytes held at once.
    pub bytes: f64,
    /// Floating-point operations.
    pub flops: f64,
    /// The option that drives the cost: its position and field name.
    pub driver: Option<(Pos, String)>,
    /// How the estimate is made up, e.g. "200000 speeds × 36 modes × 18 coordinates".
    pub detail: String,
}

impl Cost {
    /// A cost driven by the option `field` at `at`.
    pub fn of<T>(at: &S<T>, field: &str, bytes: f64, flops: f64, detail: impl Into<String>) -> Cost {
        Cost { bytes, flops, driver: Some((Pos::from_location(&at.referenced), field.into())), detail: detail.into() }
    }

    /// This cost `times` over (e.g. once per `over` value).
    pub fn times(mut self, times: f64, why: &str) -> Cost {
        if times != 1.0 {
            self.bytes *= times;
            self.flops *= times;
            self.detail = if self.detail.is_empty() { why.to_string() } else { format!("{} × {why}", self.detail) };
        }
        self
    }
}

/// A byte count for people: "4.5 GiB".
pub fn bytes_text(b: f64) -> String {
    if b >= 1024.0 * MIB {
        format!("{:.1} GiB", b / (1024.0 * MIB))
    } else if b >= MIB {
        format!("{:.0} MiB", b / MIB)
    } else {
        format!("{:.0} kiB", b / 1024.0)
    }
}

/// A duration for people from a flop count, at a conservative 2 GFLOP/s.
fn time_text(flops: f64) -> String {
    let s = flops / 2e9;
    if s >= 7200.0 {
        format!("about {:.0} h", s / 3600.0)
    } else if s >= 120.0 {
        format!("about {:.0} min", s / 60.0)
    } else {
        format!("about {s:.0} s")
    }
}

impl CheckCtx<'_> {
    /// Refuses a cost over the budget, at the option that drives it.
    pub fn within_budget(&self, cost: &Cost) -> Result<()> {
        let l = self.limits;
        // Past a terabyte (or a petaflop) no budget is meant: say so instead of suggesting one.
        let absurd = cost.bytes > 1e12 || cost.flops > 1e15;
        let (what, hint) = if cost.bytes.is_nan() || cost.bytes > l.memory_bytes {
            (
                format!(
                    "needs about {} of memory ({}), over the budget of {}",
                    bytes_text(cost.bytes),
                    cost.detail,
                    bytes_text(l.memory_bytes)
                ),
                format!(
                    "ask for less, or raise the budget if the machine has the memory: `limits: {{memory_mib: {:.0}}}` in the spec or `--max-memory {:.0}`",
                    (cost.bytes * 1.5 / MIB).ceil(),
                    (cost.bytes * 1.5 / MIB).ceil()
                ),
            )
        } else if cost.flops.is_nan() || cost.flops > l.flops {
            (
                format!(
                    "needs about {:.3e} floating-point operations ({}; {} at 2 GFLOP/s), over the budget of {:.3e}",
                    cost.flops,
                    cost.detail,
                    time_text(cost.flops),
                    l.flops
                ),
                format!(
                    "ask for less, or raise the budget if you mean it: `limits: {{work_gflop: {:.0}}}` in the spec",
                    (cost.flops * 1.5 / 1e9).ceil()
                ),
            )
        } else {
            return Ok(());
        };
        let hint = if absurd { "ask for less: this is beyond any machine".to_string() } else { hint };
        let (pos, field) = cost.driver.clone().unwrap_or((Pos::from_location(&self.kind.referenced), "kind".into()));
        Err(self.source.error_at(pos, format!("{}.{field}", self.at), what, Some(hint)))
    }
}

/// A count as f64 from a product that may overflow: `None` on overflow.
pub fn checked_count(factors: &[u64]) -> Option<u64> {
    factors.iter().try_fold(1u64, |acc, &f| acc.checked_mul(f))
}

/// Memory and work of `count` state-space eigenproblems of an `n`-DOF model whose modes (shapes
/// included) are all kept: 2n modes of n complex coordinates each (≈ 21·n + 300 bytes per mode as measured
/// on Campbell sweeps of 3 and 64 planets, solved and tracked copies included), ≈ 30·(2n)³ flops per solve.
pub fn eigen_cost(count: f64, n: usize) -> (f64, f64) {
    let (n, s) = (n as f64, 2.0 * n as f64);
    (count * s * (21.0 * n + 300.0), count * 30.0 * s.powi(3))
}

/// Memory and work of `count` complex dense solves of an `n`-DOF dynamic stiffness keeping `kept`
/// complex numbers each: an LU of ≈ (8/3)·n³ real flops ×4 for complex arithmetic.
pub fn solve_cost(count: f64, n: usize, kept: f64) -> (f64, f64) {
    let n = n as f64;
    (count * kept * 16.0 + 64.0 * n * n, count * (11.0 * n.powi(3) + 8.0 * n * n))
}

/// The number of speeds of a sweep refined to at most `step` between listed speeds (without building
/// them): what the Campbell and damping sweeps solve.
pub fn refined_count(speeds: &[f64], step: f64) -> f64 {
    let mut n = speeds.len() as f64;
    for w in speeds.windows(2) {
        n += ((w[1] - w[0]).abs() / step).ceil().max(1.0) - 1.0;
    }
    n
}

/// An upper bound of the highest natural frequency of a gear, rad/s (Gershgorin: ω²_max ≤ max_i
/// Σ_j |K_ij| / M_ii for the diagonal M): how small an explicit integrator's steps must be.
pub fn omega_max(m: &crate::model::GearModel) -> f64 {
    let n = m.n();
    (0..n).map(|i| (0..n).map(|j| m.k[(i, j)].abs()).sum::<f64>() / m.m[(i, i)]).fold(0.0, f64::max).sqrt()
}
