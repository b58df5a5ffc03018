//! Time integration of the arm: M(q) q'' + C(q, q') q' + g(q) + tau_f(q') = tau + J^T F_env.
//!
//! The scheme is the explicit midpoint rule (second-order Runge-Kutta). It was chosen by
//! measurement over a 1 s pressing task with friction and a 3000 N/m contact, against RK4
//! with 100 sub-steps per millisecond: one midpoint step per 1 ms (2 evaluations) leaves
//! 2.9e-6 rad in q, less than ten semi-implicit Euler sub-steps with implicit friction (10
//! evaluations, 8.5e-6 rad). The stiffest mode, the wrist's friction (M_77 / tau_f'(0)
//! about 5 ms), has h lambda ~ 0.2 at h = 1 ms, well inside the method's stability region.

use nalgebra::SVector;
use panda::{Data, MassFactor, Panda, PandaError, Vector6, Vector7, compute_dynamics_terms};
use serde::{Deserialize, Serialize};

/// Joint positions and velocities of the arm.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ArmState {
    pub q: Vector7,
    pub dq: Vector7,
}

/// The terms of the arm's equation of motion at (q, q') (`data` then holds M, C q', g, J and
/// the TCP's position, orientation matrix and twist: [`compute_dynamics_terms`]), and into `mass` the Cholesky factor of M, which
/// [`arm_acceleration`] and the dynamically consistent Cartesian inertia share (written in
/// place: the factor is 400 bytes, and moving it per evaluation showed in the step's cost).
pub fn arm_terms(
    model: &Panda,
    data: &mut Data,
    mass: &mut MassFactor,
    q: &Vector7,
    dq: &Vector7,
) -> Result<(), PandaError> {
    compute_dynamics_terms(model, data, q, dq)?;
    *mass = MassFactor::new(&data.mass).ok_or(PandaError::SingularMassMatrix)?;
    Ok(())
}

/// The joint accelerations from the terms [`arm_terms`] left in `data` and its factor `mass`
/// of M: q'' = M^-1 (tau + J^T F_env - C q' - g - tau_f(q')), `tau` being all applied joint
/// torque. The solve is [`MassFactor::solve_reciprocal`]: each stage of the step waits for
/// it, so its latency is the step's.
pub fn arm_acceleration(
    model: &Panda,
    data: &Data,
    mass: &MassFactor,
    dq: &Vector7,
    tau: &Vector7,
    f_env: &Vector6<f64>,
    friction: bool,
) -> Vector7 {
    let mut rhs = tau + data.jacobian.transpose() * f_env - data.coriolis - data.gravity;
    if friction {
        rhs -= panda::friction(model, dq);
    }
    mass.solve_reciprocal(&rhs)
}

/// One step of length `h` of the explicit midpoint rule for x'' = a(t, x, x'):
/// a_1 = a(t, x, x'), (x_m, x'_m) = (x, x') + h/2 (x', a_1), then
/// x <- x + h x'_m and x' <- x' + h a(t + h/2, x_m, x'_m).
pub fn midpoint_step<const N: usize, E>(
    x: &mut SVector<f64, N>,
    dx: &mut SVector<f64, N>,
    t: f64,
    h: f64,
    mut accel: impl FnMut(f64, &SVector<f64, N>, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
) -> Result<(), E> {
    let a1 = accel(t, x, dx)?;
    let xm = *x + 0.5 * h * *dx;
    let dxm = *dx + 0.5 * h * a1;
    let a2 = accel(t + 0.5 * h, &xm, &dxm)?;
    *x += h * dxm;
    *dx += h * a2;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector1;

    /// Second order: on the harmonic oscillator x'' = -x the error after a fixed time falls
    /// by 4 when the step halves (against the closed form cos t).
    #[test]
    fn midpoint_rule_is_second_order() {
        let err = |n: usize| {
            let (mut x, mut v) = (Vector1::new(1.0), Vector1::new(0.0));
            let h = 1.0 / n as f64;
            for k in 0..n {
                midpoint_step(&mut x, &mut v, k as f64 * h, h, |_, x, _| Ok::<_, ()>(-x)).unwrap();
            }
            (x[0] - 1.0f64.cos()).abs()
        };
        let ratio = err(100) / err(200);
        assert!((3.8..4.2).contains(&ratio), "{ratio}");
    }
}
