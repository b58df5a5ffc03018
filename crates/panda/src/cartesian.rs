//! Cartesian (operational-space) inertia at the TCP.

use nalgebra::Matrix6;

use crate::linalg::Cholesky;
use crate::{Data, PandaError};

/// Which Cartesian inertia [`cartesian_inertia`] computes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum CartesianInertia {
    /// Formenti et al. 2022, eq. 5: `Mx = (J^T)^+ M J^+` with `J^+ = J^T (J J^T)^-1`
    /// (the kinetic-energy-preserving projection through the right pseudoinverse). The default.
    #[default]
    Pseudoinverse,
    /// Khatib's dynamically consistent `Mx = (J M^-1 J^T)^-1` (operational-space inertia).
    DynamicallyConsistent,
}

/// Relative pivot threshold below which a 6x6 SPD matrix is treated as singular
/// (smallest over largest squared Cholesky pivot).
const SINGULAR_PIVOT_RATIO: f64 = 1e-12;

fn cholesky_checked(a: &Matrix6<f64>) -> Result<Cholesky<6>, PandaError> {
    match Cholesky::new(a) {
        Some(c) if c.pivot_ratio() > SINGULAR_PIVOT_RATIO => Ok(c),
        _ => Err(PandaError::SingularJacobian),
    }
}

/// Cartesian inertia at the TCP from `data.mass` and `data.jacobian` (call
/// [`crate::compute_all_terms`] first). Rows/columns `[linear; angular]`, base frame.
///
/// Errors: [`PandaError::SingularJacobian`] when `J J^T` (resp. `J M^-1 J^T`) is numerically
/// singular (squared-pivot ratio below 1e-12, or non-finite entries);
/// [`PandaError::SingularMassMatrix`] when `M` is not positive definite.
pub fn cartesian_inertia(data: &Data, kind: CartesianInertia) -> Result<Matrix6<f64>, PandaError> {
    let j = &data.jacobian;
    let lambda = match kind {
        CartesianInertia::Pseudoinverse => {
            // (J^T)^+ M J^+ = X M X^T with X = (J^+)^T = (J J^T)^-1 J.
            let chol = cholesky_checked(&(j * j.transpose()))?;
            let x = chol.solve(j);
            x * data.mass * x.transpose()
        }
        CartesianInertia::DynamicallyConsistent => {
            let chol_m = Cholesky::new(&data.mass).ok_or(PandaError::SingularMassMatrix)?;
            let x = chol_m.solve(&j.transpose()); // M^-1 J^T
            cholesky_checked(&(j * x))?.inverse()
        }
    };
    Ok((lambda + lambda.transpose()) * 0.5)
}
