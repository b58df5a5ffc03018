//! Joint friction: the smooth sigmoid model identified by Gaz et al. 2019 (supplementary Table I,
//! `get_FrictionTorque.m`).

use crate::{Panda, Vector7};

#[inline]
pub(crate) fn sigmoid(x: f64) -> f64 {
    1.0 / (1.0 + (-x).exp())
}

/// Friction torques `tau_f,j = phi1_j / (1 + exp(-phi2_j (q'_j + phi3_j))) - phi1_j / (1 + exp(-phi2_j phi3_j))`.
///
/// `tau_f(0) = 0`; it sits on the left-hand side (`M q'' + C q' + g + tau_f = tau`), i.e. it
/// opposes motion. Non-finite `dq` gives non-finite torques (no error: the function is total).
/// The second sigmoid, a constant of the model, is cached in it.
pub fn friction(model: &Panda, dq: &Vector7) -> Vector7 {
    let (f, at_rest) = (model.friction(), &model.friction_sigmoid_at_rest);
    Vector7::from_fn(|j, _| f.phi1[j] * (sigmoid(f.phi2[j] * (dq[j] + f.phi3[j])) - at_rest[j]))
}

/// Derivative `d tau_f,j / d q'_j` of [`friction`] (the diagonal of its Jacobian), for implicit
/// integration: `phi1 phi2 s (1 - s)` with `s = sigmoid(phi2 (q' + phi3))`.
pub fn friction_derivative(model: &Panda, dq: &Vector7) -> Vector7 {
    let f = model.friction();
    Vector7::from_fn(|j, _| {
        let s = sigmoid(f.phi2[j] * (dq[j] + f.phi3[j]));
        f.phi1[j] * f.phi2[j] * s * (1.0 - s)
    })
}
