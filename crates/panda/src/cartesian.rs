//! Cartesian (operational-space) inertia at the TCP.

use nalgebra::{Cholesky, Const, Matrix6};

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

/// Relative pivot threshold below which a 6x6 SPD matrix is treated as singular.
const SINGULAR_PIVOT_RATIO: f64 = 1e-12;

/// Cholesky factorisation that also rejects numerically singular matrices (smallest squared pivot
/// below `SINGULAR_PIVOT_RATIO` times the largest; every pivot bounds the smallest eigenvalue
/// from above).
fn cholesky_checked(a: Matrix6<f64>) -> Option<Cholesky<f64, Const<6>>> {
    if !a.iter().all(|x| x.is_finite()) {
        return None;
    }
    let chol = Cholesky::new(a)?;
    let l = chol.l_dirty();
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for i in 0..6 {
        let p = l[(i, i)] * l[(i, i)];
        lo = lo.min(p);
        hi = hi.max(p);
    }
    (lo > SINGULAR_PIVOT_RATIO * hi).then_some(chol)
}

/// Cartesian inertia at the TCP from `data.mass` and `data.jacobian` (call
/// [`crate::compute_all_terms`] first). Rows/columns `[linear; angular]`, base frame.
pub fn cartesian_inertia(data: &Data, kind: CartesianInertia) -> Result<Matrix6<f64>, PandaError> {
    let j = &data.jacobian;
    let lambda = match kind {
        CartesianInertia::Pseudoinverse => {
            // (J^T)^+ M J^+ = A^-1 (J M J^T) A^-1, A = J J^T.
            let chol = cholesky_checked(j * j.transpose()).ok_or(PandaError::SingularJacobian)?;
            let b = j * data.mass * j.transpose();
            let y = chol.solve(&b); // A^-1 B
            chol.solve(&y.transpose()).transpose() // (A^-1 (A^-1 B)^T)^T = A^-1 B A^-1
        }
        CartesianInertia::DynamicallyConsistent => {
            let chol_m = Cholesky::new(data.mass).ok_or(PandaError::SingularMassMatrix)?;
            let x = chol_m.solve(&j.transpose()); // M^-1 J^T
            let chol = cholesky_checked(j * x).ok_or(PandaError::SingularJacobian)?;
            chol.inverse()
        }
    };
    Ok((lambda + lambda.transpose()) * 0.5)
}
