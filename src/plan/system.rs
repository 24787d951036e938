//! The `system:` block: a plain second-order system M q'' + C q' + K q = f given by its matrices, instead of
//! a gear (the 3-DOF example of thesis section 7.1.1). Only analyses that need no gear geometry accept it.

use super::{Source, S};
use crate::error::Result;
use crate::model::SecondOrder;
use crate::numerics::Mat;
use serde::Deserialize;

/// `system: {mass, damping, stiffness}` (square matrices, rows as lists).
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SystemSpec {
    /// Mass matrix, kg.
    pub mass: S<Vec<Vec<f64>>>,
    /// Viscous damping matrix, N·s/m (default zero).
    #[serde(default)]
    pub damping: Option<S<Vec<Vec<f64>>>>,
    /// Stiffness matrix, N/m.
    pub stiffness: S<Vec<Vec<f64>>>,
}

fn matrix(src: &Source, m: &S<Vec<Vec<f64>>>, field: &str, n: Option<usize>) -> Result<Mat<f64>> {
    let rows = &m.value;
    let size = n.unwrap_or(rows.len());
    if rows.is_empty() || rows.len() > 500 || rows.len() != size || rows.iter().any(|r| r.len() != size) {
        return Err(src.error(
            m,
            format!("system.{field}"),
            format!("must be a square {size}×{size} matrix (a list of {size} rows of {size} numbers)"),
            None,
        ));
    }
    if rows.iter().flatten().any(|x| !x.is_finite()) {
        return Err(src.error(m, format!("system.{field}"), "entries must be finite numbers", None));
    }
    let a = Mat::from_fn(size, size, |i, j| rows[i][j]);
    let asym = (0..size)
        .flat_map(|i| (0..size).map(move |j| (i, j)))
        .any(|(i, j)| (a[(i, j)] - a[(j, i)]).abs() > 1e-12 * (a[(i, j)].abs() + a[(j, i)].abs()));
    if asym {
        return Err(src.error(m, format!("system.{field}"), "must be symmetric", None));
    }
    Ok(a)
}

impl SystemSpec {
    /// Validates the matrices: square, equal sizes, symmetric, M positive definite.
    pub fn check(&self, src: &Source) -> Result<SecondOrder> {
        let m = matrix(src, &self.mass, "mass", None)?;
        let n = m.nrows();
        if !crate::numerics::positive_definite(&m) {
            return Err(src.error(
                &self.mass,
                "system.mass",
                "the mass matrix is not positive definite",
                Some("every mode needs mass: check for zero or negative diagonal entries".into()),
            ));
        }
        let k = matrix(src, &self.stiffness, "stiffness", Some(n))?;
        let c = match &self.damping {
            Some(c) => matrix(src, c, "damping", Some(n))?,
            None => Mat::zeros(n, n),
        };
        Ok(SecondOrder { m, c, k, kh: None })
    }
}
