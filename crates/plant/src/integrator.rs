//! Time integration of the arm: M(q) q'' + C(q, q') q' + g(q) + tau_f(q') = tau + J^T F_env.

use nalgebra::Cholesky;
use panda::{Data, Panda, PandaError, Vector6, Vector7, compute_all_terms};
use serde::{Deserialize, Serialize};

/// Joint positions and velocities of the arm.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ArmState {
    pub q: Vector7,
    pub dq: Vector7,
}

/// The terms of the arm's equation of motion at `state` (`data` then holds M, C q', g, J and
/// the TCP's pose and twist).
pub fn arm_terms(model: &Panda, data: &mut Data, state: &ArmState) -> Result<(), PandaError> {
    compute_all_terms(model, data, &state.q, &state.dq)
}

/// One sub-step of length `dt` from the terms [`arm_terms`] left in `data`: semi-implicit
/// (symplectic) Euler, with the joint friction linearly implicit because its time constants
/// (M_jj / tau_f'(0), a few ms at the wrist) are close to the sub-step:
///
/// (M + dt diag(tau_f'(q'_k))) (q'_{k+1} - q'_k) = dt (tau + J^T F_env - C q'_k - g - tau_f(q'_k)),
/// q_{k+1} = q_k + dt q'_{k+1},
///
/// with every term at (q_k, q'_k) and `tau` (all applied joint torque) held over the sub-step.
pub fn arm_substep(
    model: &Panda,
    data: &Data,
    state: &mut ArmState,
    tau: &Vector7,
    f_env: &Vector6<f64>,
    friction: bool,
    dt: f64,
) -> Result<(), PandaError> {
    let mut rhs = tau + data.jacobian.transpose() * f_env - data.coriolis - data.gravity;
    let mut lhs = data.mass;
    if friction {
        rhs -= panda::friction(model, &state.dq);
        let slope = panda::friction_derivative(model, &state.dq);
        for j in 0..7 {
            lhs[(j, j)] += dt * slope[j];
        }
    }
    let chol = Cholesky::new(lhs).ok_or(PandaError::SingularMassMatrix)?;
    state.dq += chol.solve(&(dt * rhs));
    state.q += dt * state.dq;
    Ok(())
}
