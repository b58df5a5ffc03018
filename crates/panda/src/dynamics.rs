//! Rigid-body dynamics: recursive Newton-Euler (RNEA), composite rigid body (CRBA), the Coriolis
//! matrix and forward dynamics (Featherstone, "Rigid Body Dynamics Algorithms", 2008, ch. 5-6),
//! all in base coordinates at the base origin (see [`crate::spatial`]).
//!
//! Equation of motion (sign convention of Gaz et al.): `M(q) q'' + C(q, q') q' + g(q) = tau`
//! (friction, see [`crate::friction`], is not included here).

use nalgebra::{Matrix6, Vector3, Vector6};

use crate::error::check_finite;
use crate::kinematics::{body_terms, fill_jacobian, placements, tcp_frame, tcp_pose};
use crate::linalg::Cholesky;
use crate::spatial::{Force, Motion};
use crate::{Data, Matrix7, Panda, PandaError, Vector7};

/// RNEA forward and backward pass with link accelerations starting from `a0` at the base
/// (`a0 = -gravity` includes gravity, Featherstone sec. 5.3). Requires [`body_terms`].
/// Fills `velocities`, `accelerations`, `forces`; returns the joint torques.
fn rnea_passes(data: &mut Data, a0: &Motion, dq: &Vector7, ddq: Option<&Vector7>) -> Vector7 {
    let mut v = Motion::default();
    let mut a = *a0;
    for i in 0..7 {
        let s = data.axes[i];
        let vj = s.scale(dq[i]);
        v = v.add(&vj);
        // a_i = a_{i-1} + S_i q''_i + v_i x S_i q'_i
        a = a.add(&v.cross_motion(&vj));
        if let Some(ddq) = ddq {
            a = a.add(&s.scale(ddq[i]));
        }
        let inertia = &data.inertias[i];
        // f_i = I_i a_i + v_i x* I_i v_i
        data.forces[i] = inertia.mul(&a).add(&v.cross_force(&inertia.mul(&v)));
        data.velocities[i] = v;
        data.accelerations[i] = a;
    }
    let mut tau = Vector7::zeros();
    let mut f = Force::default();
    for i in (0..7).rev() {
        f = f.add(&data.forces[i]);
        tau[i] = data.axes[i].dot(&f);
    }
    tau
}

/// Base acceleration that accounts for gravity: `(0, -g)`.
fn gravity_motion(model: &Panda) -> Motion {
    Motion {
        w: Vector3::zeros(),
        v: -model.gravity,
    }
}

/// Composite inertias, CRBA mass matrix and gravity torques (Featherstone Table 6.2; with base
/// coordinates the composite inertia is a plain sum and `M_ij = S_i^T I^c_j S_j`, `i <= j`).
/// Requires [`body_terms`].
fn composite_terms(model: &Panda, data: &mut Data) {
    let a_g = gravity_motion(model);
    let mut ic = data.inertias[6];
    for j in (0..7).rev() {
        if j < 6 {
            ic = ic.add(&data.inertias[j]);
        }
        data.composite[j] = ic;
        let f = ic.mul(&data.axes[j]);
        for i in 0..=j {
            let m = data.axes[i].dot(&f);
            data.mass[(i, j)] = m;
            data.mass[(j, i)] = m;
        }
        // I^c_j (0, -g): moment h x (-g), force -m g
        let f_g = Force {
            n: ic.h.cross(&a_g.v),
            f: a_g.v * ic.m,
        };
        data.gravity[j] = data.axes[j].dot(&f_g);
    }
}

/// Kinematics + M + C q' + g (no Jacobian).
fn dynamics_terms(model: &Panda, data: &mut Data, q: &Vector7, dq: &Vector7) {
    placements(model, data, q);
    body_terms(model, data);
    data.coriolis = rnea_passes(data, &Motion::default(), dq, None);
    composite_terms(model, data);
}

/// Everything at once (Pinocchio's `computeAllTerms`): forward kinematics and TCP pose, the TCP
/// Jacobian `J`, twist `J q'`, `J'(q, q') q'`, `M(q)` (CRBA), `C(q, q') q'` (RNEA with `q'' = 0`
/// and no gravity) and `g(q)`: [`compute_dynamics_terms`], then the TCP transform `tcp` and
/// the pose vector `pose`.
pub fn compute_all_terms(
    model: &Panda,
    data: &mut Data,
    q: &Vector7,
    dq: &Vector7,
) -> Result<(), PandaError> {
    compute_dynamics_terms(model, data, q, dq)?;
    tcp_pose(data);
    Ok(())
}

/// [`compute_all_terms`] without the TCP's orientation outputs, for a simulation or control
/// step that does not read them (each costs three `atan2` and a quaternion): fills the
/// placements, `tcp_rotation`, `tcp_position`, `jacobian`, `twist`, `jdot_qdot`, `mass`,
/// `coriolis` and `gravity`, with the same values as [`compute_all_terms`] bit for bit, and
/// leaves `tcp` and `pose` as they were ([`crate::pose_from_rotation_translation`] gives the
/// pose from `tcp_rotation` and `tcp_position`).
///
/// `J' q'` is the classical acceleration of the TCP for `q'' = 0` from the same RNEA pass:
/// with the spatial acceleration `(w', a_O)` of link 7, `J' q' = [a_O + w' x p + w x v_p; w']`.
pub fn compute_dynamics_terms(
    model: &Panda,
    data: &mut Data,
    q: &Vector7,
    dq: &Vector7,
) -> Result<(), PandaError> {
    check_finite("q", q)?;
    check_finite("dq", dq)?;
    dynamics_terms(model, data, q, dq);
    tcp_frame(model, data);
    fill_jacobian(data);
    let p = data.tcp_position;
    let v = data.velocities[6];
    let a = data.accelerations[6];
    let v_p = v.linear_at(&p);
    let a_p = a.linear_at(&p) + v.w.cross(&v_p);
    data.twist = Vector6::new(v_p.x, v_p.y, v_p.z, v.w.x, v.w.y, v.w.z);
    data.jdot_qdot = Vector6::new(a_p.x, a_p.y, a_p.z, a.w.x, a.w.y, a.w.z);
    Ok(())
}

/// Inverse dynamics by recursive Newton-Euler (Featherstone Table 5.1), with gravity:
/// `tau = M(q) q'' + C(q, q') q' + g(q)`.
pub fn rnea(
    model: &Panda,
    data: &mut Data,
    q: &Vector7,
    dq: &Vector7,
    ddq: &Vector7,
) -> Result<Vector7, PandaError> {
    check_finite("q", q)?;
    check_finite("dq", dq)?;
    check_finite("ddq", ddq)?;
    placements(model, data, q);
    body_terms(model, data);
    Ok(rnea_passes(data, &gravity_motion(model), dq, Some(ddq)))
}

/// Joint-space mass matrix `M(q)` by the composite rigid body algorithm (Featherstone Table 6.2).
/// Also fills `data.gravity`.
pub fn crba<'a>(model: &Panda, data: &'a mut Data, q: &Vector7) -> Result<&'a Matrix7, PandaError> {
    check_finite("q", q)?;
    placements(model, data, q);
    body_terms(model, data);
    composite_terms(model, data);
    Ok(&data.mass)
}

/// Gravity torques `g(q)` (Pinocchio's `computeGeneralizedGravity`).
pub fn gravity_torques(model: &Panda, data: &mut Data, q: &Vector7) -> Result<Vector7, PandaError> {
    crba(model, data, q)?;
    Ok(data.gravity)
}

/// A Coriolis matrix `C(q, q')` with `C q'` the Coriolis/centrifugal torques and `M' - 2C`
/// skew-symmetric.
///
/// Factorisation of Niemeyer & Slotine (1991) / Echeverria et al. (2016), as in Pinocchio's
/// `computeCoriolisMatrix`: `C = sum_k J_k^T (I_k J_k' + B_k J_k)` with the body Jacobians `J_k`
/// (columns `S_j`, `j <= k`), `J_k'` (columns `S_j' = v_j x S_j`) and
/// `B_k = 1/2 (v_k x* I_k - I_k v_k x + (I_k v_k) x-bar*)`, where `(f x-bar*) v = v x* f`.
/// Then `I_k' - 2 B_k = -(I_k v_k) x-bar*` is skew, hence `M' - 2C` is. This `C` equals the
/// Christoffel-symbol form.
pub fn coriolis_matrix(
    model: &Panda,
    data: &mut Data,
    q: &Vector7,
    dq: &Vector7,
) -> Result<Matrix7, PandaError> {
    check_finite("q", q)?;
    check_finite("dq", dq)?;
    placements(model, data, q);
    body_terms(model, data);
    let mut v = Motion::default();
    let mut s = [Vector6::zeros(); 7];
    let mut sdot = [Vector6::zeros(); 7];
    let mut ic = [Matrix6::zeros(); 7];
    let mut bc = [Matrix6::zeros(); 7];
    for k in 0..7 {
        v = v.add(&data.axes[k].scale(dq[k]));
        data.velocities[k] = v;
        s[k] = data.axes[k].to_vector();
        sdot[k] = v.cross_motion(&data.axes[k]).to_vector();
        let i6 = data.inertias[k].matrix();
        let iv = data.inertias[k].mul(&v);
        ic[k] = i6;
        bc[k] = (v.cross_force_matrix() * i6 - i6 * v.cross_matrix() + iv.bar_matrix()) * 0.5;
    }
    for k in (0..6).rev() {
        let (next_i, next_b) = (ic[k + 1], bc[k + 1]);
        ic[k] += next_i;
        bc[k] += next_b;
    }
    let mut c = Matrix7::zeros();
    for j in 0..7 {
        for i in 0..7 {
            let m = i.max(j);
            c[(i, j)] = s[i].dot(&(ic[m] * sdot[j] + bc[m] * s[j]));
        }
    }
    Ok(c)
}

/// Forward dynamics `q'' = M^-1 (tau - C q' - g)` by a Cholesky solve of the CRBA mass matrix
/// (no friction: subtract [`crate::friction`] from `tau` if wanted). Also fills `data.mass`,
/// `data.coriolis` and `data.gravity`.
pub fn forward_dynamics(
    model: &Panda,
    data: &mut Data,
    q: &Vector7,
    dq: &Vector7,
    tau: &Vector7,
) -> Result<Vector7, PandaError> {
    check_finite("q", q)?;
    check_finite("dq", dq)?;
    check_finite("tau", tau)?;
    dynamics_terms(model, data, q, dq);
    let chol = Cholesky::new(&data.mass).ok_or(PandaError::SingularMassMatrix)?;
    Ok(chol.solve(&(tau - data.coriolis - data.gravity)))
}
