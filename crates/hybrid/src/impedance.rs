//! Impedance control (eq. 4) with the Mx J'q' compensation.

use nalgebra::{Matrix6, Vector6};

/// Eq. 4 for one DoF with a diagonal Cartesian inertia `m` (Cartesian mode):
/// `F_IMP = m ddx0 - (m/Md)(Kd e + Dd e') + (m/Md - 1) F_env`.
#[allow(clippy::too_many_arguments)]
pub fn f_imp_dof(m: f64, md: f64, kd: f64, dd: f64, e: f64, de: f64, ddx0: f64, f_env: f64) -> f64 {
    m * ddx0 - m / md * (kd * e + dd * de) + (m / md - 1.0) * f_env
}

/// Eq. 4 with the full Cartesian inertia (panda mode), minus `Mx J'q'`:
/// `F_IMP = Mx [ddx0 + Md^-1 (F_env - Kd e - Dd e') - J'q'] - F_env`.
///
/// Derivation: with `tau = J^T F + C q' + g`, the TCP obeys `Mx (x'' - J'q') = F + F_env`
/// (exact for the dynamically consistent Mx), so this F gives `x'' = ddx0 + e''` with
/// `Md e'' + Dd e' + Kd e = F_env` (eq. 1). `jdq` = J'q' (pass zeros to switch it off).
#[allow(clippy::too_many_arguments)]
pub fn f_imp(
    mx: &Matrix6<f64>,
    md: &Vector6<f64>,
    kd: &Vector6<f64>,
    dd: &Vector6<f64>,
    e: &Vector6<f64>,
    de: &Vector6<f64>,
    ddx0: &Vector6<f64>,
    f_env: &Vector6<f64>,
    jdq: &Vector6<f64>,
) -> Vector6<f64> {
    let w = Vector6::from_fn(|i, _| {
        ddx0[i] + (f_env[i] - kd[i] * e[i] - dd[i] * de[i]) / md[i] - jdq[i]
    });
    mx * w - f_env
}
