//! Property tests of the Panda model against independent references: definitions, finite
//! differences, a second algorithm, and physics (energy conservation). Random `q` within the
//! joint limits, random `q'` within the velocity limits.

use nalgebra::{Rotation3, SymmetricEigen};
use panda::{
    CartesianInertia, Data, Matrix6, Matrix6x7, Matrix7, Panda, PandaError, Vector3, Vector6,
    Vector7, cartesian_inertia, compute_all_terms, coriolis_matrix, crba,
    dynamically_consistent_diagonal, forward_dynamics, forward_kinematics, friction,
    friction_derivative, gravity_torques, isometry_from_pose, jacobian, pose_from_isometry, rnea,
};
use proptest::prelude::*;
use proptest::test_runner::Config;

fn model() -> Panda {
    Panda::gaz2019()
}

fn q_strategy() -> impl Strategy<Value = Vector7> {
    prop::array::uniform7(0.0..1.0f64).prop_map(|u| {
        let l = model().limits;
        Vector7::from_fn(|i, _| l.q_min[i] + u[i] * (l.q_max[i] - l.q_min[i]))
    })
}

fn dq_strategy() -> impl Strategy<Value = Vector7> {
    prop::array::uniform7(-1.0..1.0f64).prop_map(|u| {
        let l = model().limits;
        Vector7::from_fn(|i, _| u[i] * l.dq_max[i])
    })
}

fn ddq_strategy() -> impl Strategy<Value = Vector7> {
    prop::array::uniform7(-1.0..1.0f64).prop_map(|u| {
        let l = model().limits;
        Vector7::from_fn(|i, _| u[i] * l.ddq_max[i])
    })
}

/// max |a - b| / max(1, max |b|)
fn rel<const R: usize, const C: usize>(
    a: &nalgebra::SMatrix<f64, R, C>,
    b: &nalgebra::SMatrix<f64, R, C>,
) -> f64 {
    (a - b).amax() / b.amax().max(1.0)
}

fn all_terms(m: &Panda, q: &Vector7, dq: &Vector7) -> Data {
    let mut d = Data::new(m);
    compute_all_terms(m, &mut d, q, dq).unwrap();
    d
}

/// Potential energy `V = -sum_i m_i g . c_i` (CoM of each body from the link frames).
fn potential_energy(m: &Panda, d: &Data) -> f64 {
    m.bodies()
        .iter()
        .enumerate()
        .map(|(i, b)| -b.mass * m.gravity.dot(&(d.positions[i] + d.rotations[i] * b.com)))
        .sum()
}

fn energy(m: &Panda, d: &mut Data, q: &Vector7, dq: &Vector7) -> f64 {
    crba(m, d, q).unwrap();
    0.5 * dq.dot(&(d.mass * dq)) + potential_energy(m, d)
}

proptest! {
    #![proptest_config(Config { cases: 128, failure_persistence: None, ..Config::default() })]

    /// M(q) is symmetric positive definite (definition; eigenvalues by nalgebra's symmetric
    /// eigensolver), and CRBA agrees with a second algorithm: column i of M = rnea(q, 0, e_i) - g.
    #[test]
    fn mass_matrix_spd_and_equal_to_rnea_columns(q in q_strategy()) {
        let m = model();
        let mut d = Data::new(&m);
        let mass = *crba(&m, &mut d, &q).unwrap();
        prop_assert!((mass - mass.transpose()).amax() < 1e-15);
        let eig = SymmetricEigen::new(mass).eigenvalues;
        prop_assert!(eig.min() > 1e-4, "min eigenvalue {}", eig.min());
        let g = rnea(&m, &mut d, &q, &Vector7::zeros(), &Vector7::zeros()).unwrap();
        for i in 0..7 {
            let col = rnea(&m, &mut d, &q, &Vector7::zeros(), &Vector7::ith(i, 1.0)).unwrap() - g;
            prop_assert!((col - mass.column(i)).amax() < 1e-12);
        }
    }

    /// M' - 2C is skew-symmetric, with M' = dM/dt along q' by central finite differences;
    /// and C(q, q') q' equals the RNEA Coriolis vector.
    #[test]
    fn mdot_minus_2c_is_skew(q in q_strategy(), dq in dq_strategy()) {
        let m = model();
        let mut d = Data::new(&m);
        let h = 1e-6;
        let mp = *crba(&m, &mut d, &(q + dq * h)).unwrap();
        let mm = *crba(&m, &mut d, &(q - dq * h)).unwrap();
        let mdot = (mp - mm) / (2.0 * h);
        let c = coriolis_matrix(&m, &mut d, &q, &dq).unwrap();
        let n = mdot - c * 2.0;
        prop_assert!((n + n.transpose()).amax() < 1e-7, "asymmetry {}", (n + n.transpose()).amax());
        let terms = all_terms(&m, &q, &dq);
        prop_assert!(rel(&(c * dq), &terms.coriolis) < 1e-12);
    }

    /// The Coriolis matrix equals the Christoffel-symbol form
    /// `C_ij = sum_k 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) q'_k`, with dM/dq_k by central
    /// finite differences.
    #[test]
    fn coriolis_matrix_is_christoffel_form(q in q_strategy(), dq in dq_strategy()) {
        let m = model();
        let mut d = Data::new(&m);
        let h = 1e-6;
        let dm: [Matrix7; 7] = core::array::from_fn(|k| {
            let mp = *crba(&m, &mut d, &(q + Vector7::ith(k, h))).unwrap();
            let mm = *crba(&m, &mut d, &(q - Vector7::ith(k, h))).unwrap();
            (mp - mm) / (2.0 * h)
        });
        let christoffel = Matrix7::from_fn(|i, j| {
            (0..7).map(|k| 0.5 * (dm[k][(i, j)] + dm[j][(i, k)] - dm[i][(j, k)]) * dq[k]).sum()
        });
        let c = coriolis_matrix(&m, &mut d, &q, &dq).unwrap();
        prop_assert!((c - christoffel).amax() < 1e-7, "{}", (c - christoffel).amax());
    }

    /// rnea(q, q', q'') = M q'' + C q' + g with M, C q', g from compute_all_terms, and
    /// forward_dynamics inverts rnea.
    #[test]
    fn rnea_equals_equation_of_motion_and_fd_inverts_it(q in q_strategy(), dq in dq_strategy(), ddq in ddq_strategy()) {
        let m = model();
        let mut d = Data::new(&m);
        let tau = rnea(&m, &mut d, &q, &dq, &ddq).unwrap();
        let t = all_terms(&m, &q, &dq);
        prop_assert!(rel(&tau, &(t.mass * ddq + t.coriolis + t.gravity)) < 1e-12);
        let ddq2 = forward_dynamics(&m, &mut d, &q, &dq, &tau).unwrap();
        prop_assert!(rel(&ddq2, &ddq) < 1e-9, "{}", rel(&ddq2, &ddq));
    }

    /// g(q) is the gradient of the potential energy V(q) = -sum m_i g . c_i (central differences).
    #[test]
    fn gravity_is_gradient_of_potential(q in q_strategy()) {
        let m = model();
        let mut d = Data::new(&m);
        let g = gravity_torques(&m, &mut d, &q).unwrap();
        let h = 1e-6;
        for i in 0..7 {
            forward_kinematics(&m, &mut d, &(q + Vector7::ith(i, h))).unwrap();
            let vp = potential_energy(&m, &d);
            forward_kinematics(&m, &mut d, &(q - Vector7::ith(i, h))).unwrap();
            let vm = potential_energy(&m, &d);
            prop_assert!(((vp - vm) / (2.0 * h) - g[i]).abs() < 1e-7);
        }
    }

    /// Jacobian against central finite differences of the forward kinematics: linear part from
    /// the TCP position, angular part from log(R(q + h e_i) R(q - h e_i)^T) / 2h; twist = J q'.
    #[test]
    fn jacobian_matches_finite_differences(q in q_strategy(), dq in dq_strategy()) {
        let m = model();
        let mut d = Data::new(&m);
        let j = *jacobian(&m, &mut d, &q).unwrap();
        let h = 1e-6;
        let mut fd = Matrix6x7::zeros();
        for i in 0..7 {
            forward_kinematics(&m, &mut d, &(q + Vector7::ith(i, h))).unwrap();
            let (pp, rp) = (d.tcp.translation.vector, d.tcp_rotation);
            forward_kinematics(&m, &mut d, &(q - Vector7::ith(i, h))).unwrap();
            let (pm, rm) = (d.tcp.translation.vector, d.tcp_rotation);
            // log of the small rotation R+ R-^T: its skew part is sin(theta) * axis, which is
            // theta * axis to O(h^3) (nalgebra's acos-based axis_angle loses half the digits here)
            let dr = rp * rm.transpose();
            let log = Vector3::new(dr[(2, 1)] - dr[(1, 2)], dr[(0, 2)] - dr[(2, 0)], dr[(1, 0)] - dr[(0, 1)]) * 0.5;
            let w = log / (2.0 * h);
            let v = (pp - pm) / (2.0 * h);
            fd.column_mut(i).copy_from(&Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z));
        }
        prop_assert!((j - fd).amax() < 1e-8, "{}", (j - fd).amax());
        let t = all_terms(&m, &q, &dq);
        prop_assert!((t.jacobian - j).amax() == 0.0);
        prop_assert!(rel(&t.twist, &(j * dq)) < 1e-14);
    }

    /// J'(q, q') q' against central finite differences of J(q) q' along the motion q + t q'.
    #[test]
    fn jdot_qdot_matches_finite_differences(q in q_strategy(), dq in dq_strategy()) {
        let m = model();
        let mut d = Data::new(&m);
        let h = 1e-6;
        let jp = *jacobian(&m, &mut d, &(q + dq * h)).unwrap();
        let jm = *jacobian(&m, &mut d, &(q - dq * h)).unwrap();
        let fd = (jp - jm) * dq / (2.0 * h);
        let t = all_terms(&m, &q, &dq);
        prop_assert!((t.jdot_qdot - fd).amax() < 1e-7, "{}", (t.jdot_qdot - fd).amax());
    }

    /// Cartesian inertias against their definitions with explicit inverses:
    /// DynamicallyConsistent^-1 = J M^-1 J^T; Pseudoinverse = (J^+)^T M J^+, J^+ = J^T (J J^T)^-1.
    #[test]
    fn cartesian_inertia_definitions(q in q_strategy()) {
        let m = model();
        let t = all_terms(&m, &q, &Vector7::zeros());
        let j = t.jacobian;
        let minv: Matrix7 = t.mass.try_inverse().unwrap();
        let dc = cartesian_inertia(&t, CartesianInertia::DynamicallyConsistent).unwrap();
        let lambda_inv = j * minv * j.transpose();
        prop_assert!((dc * lambda_inv - Matrix6::identity()).amax() < 1e-6);
        // Its diagonal from the Cholesky factor of M, against the explicit inverse.
        let diag = dynamically_consistent_diagonal(&j, &t.mass.cholesky().unwrap().l()).unwrap();
        let reference_dc = lambda_inv.try_inverse().unwrap();
        let kappa_dc = {
            let e = SymmetricEigen::new(lambda_inv).eigenvalues;
            e.max() / e.min()
        };
        let diag_err = rel(&diag, &reference_dc.diagonal());
        prop_assert!(diag_err < 1e-14 * kappa_dc, "{} kappa {}", diag_err, kappa_dc);
        let jpinv = j.transpose() * (j * j.transpose()).try_inverse().unwrap();
        let reference = jpinv.transpose() * t.mass * jpinv;
        let pi = cartesian_inertia(&t, CartesianInertia::Pseudoinverse).unwrap();
        let kappa = {
            let e = SymmetricEigen::new(j * j.transpose()).eigenvalues;
            e.max() / e.min()
        };
        prop_assert!(rel(&pi, &reference) < 1e-13 * kappa, "{} kappa {}", rel(&pi, &reference), kappa);
        prop_assert!(CartesianInertia::default() == CartesianInertia::Pseudoinverse);
    }

    /// Friction: zero at rest, dissipative (q'_j tau_f,j >= 0: opposes motion on the LHS),
    /// bounded by phi1, derivative matches central differences.
    #[test]
    fn friction_properties(dq in dq_strategy()) {
        let m = model();
        prop_assert!(friction(&m, &Vector7::zeros()).amax() == 0.0);
        let f = friction(&m, &dq);
        let h = 1e-6;
        let fd = (friction(&m, &(dq + Vector7::repeat(h))) - friction(&m, &(dq - Vector7::repeat(h)))) / (2.0 * h);
        let df = friction_derivative(&m, &dq);
        for j in 0..7 {
            prop_assert!(dq[j] * f[j] >= 0.0);
            prop_assert!(f[j].abs() < m.friction().phi1[j]);
            prop_assert!((fd[j] - df[j]).abs() < 1e-6);
        }
    }

    /// Non-finite input gives the typed error naming the argument and index, in every function.
    #[test]
    fn non_finite_input_is_a_typed_error(q in q_strategy(), index in 0usize..7, which in 0usize..4, inf in any::<bool>()) {
        let m = model();
        let mut d = Data::new(&m);
        let bad = if inf { f64::NEG_INFINITY } else { f64::NAN };
        let mut v = [q, Vector7::zeros(), Vector7::zeros(), Vector7::zeros()];
        v[which][index] = bad;
        let [q, dq, ddq, tau] = v;
        let name = ["q", "dq", "ddq", "tau"][which];
        let is_expected = |e: PandaError| matches!(e, PandaError::NonFinite { argument, index: i, .. } if argument == name && i == index);
        if which != 3 {
            prop_assert!(is_expected(rnea(&m, &mut d, &q, &dq, &ddq).unwrap_err()));
        }
        if which != 2 {
            prop_assert!(is_expected(forward_dynamics(&m, &mut d, &q, &dq, &tau).unwrap_err()));
        }
        if which <= 1 {
            prop_assert!(is_expected(compute_all_terms(&m, &mut d, &q, &dq).unwrap_err()));
            prop_assert!(is_expected(coriolis_matrix(&m, &mut d, &q, &dq).unwrap_err()));
        }
        if which == 0 {
            prop_assert!(is_expected(forward_kinematics(&m, &mut d, &q).unwrap_err()));
            prop_assert!(is_expected(crba(&m, &mut d, &q).map(|_| ()).unwrap_err()));
            prop_assert!(is_expected(jacobian(&m, &mut d, &q).map(|_| ()).unwrap_err()));
            prop_assert!(is_expected(m.limits.check_position(&q).unwrap_err()));
        }
    }

    /// pose_from_isometry and isometry_from_pose are inverse (R = Rz(yaw) Ry(pitch) Rx(roll)),
    /// and the pose in Data matches the TCP transform. Roll and yaw are extracted from entries
    /// of size cos(pitch), so near the representation's singularity (pitch = +-pi/2) their
    /// rounding error grows like eps / |cos(pitch)|, and so does the rebuilt rotation's: the
    /// bound carries that term (a configuration with cos(pitch) = 3.3e-4 rebuilt to 1.7e-14).
    #[test]
    fn pose_round_trip(q in q_strategy()) {
        let m = model();
        let t = all_terms(&m, &q, &Vector7::zeros());
        prop_assert!(rel(&pose_from_isometry(&t.tcp), &t.pose) < 1e-13);
        let (r, p, y) = (t.pose[3], t.pose[4], t.pose[5]);
        let bound = 1e-14 + 1e-15 / p.cos().abs();
        let back = isometry_from_pose(&t.pose);
        let err = (back.to_homogeneous() - t.tcp.to_homogeneous()).amax();
        prop_assert!(err < bound, "{} >= {} (pitch {})", err, bound, p);
        let rzyx = Rotation3::from_axis_angle(&Vector3::z_axis(), y)
            * Rotation3::from_axis_angle(&Vector3::y_axis(), p)
            * Rotation3::from_axis_angle(&Vector3::x_axis(), r);
        prop_assert!((rzyx.matrix() - t.tcp_rotation).amax() < bound);
    }
}

proptest! {
    #![proptest_config(Config { cases: 8, failure_persistence: None, ..Config::default() })]

    /// Energy balance of the unforced, frictionless arm under gravity: the total energy
    /// 1/2 q'^T M q' + V(q) stays constant over 0.1 s of RK4 with dt = 1e-4 s: drift below
    /// 1e-9 J (observed ~1e-13 J) while the kinetic energy typically changes by 0.1..10 J. A
    /// C q' or g inconsistent with M and V breaks this at the 1e-3 J level or worse. The test
    /// is not vacuous: the arm moves (some joint by more than 1 mrad); its kinetic energy may
    /// change little when it starts near a balance of gravity and velocity (3e-4 J seen).
    #[test]
    fn energy_is_conserved_without_friction(q0 in q_strategy(), dq0 in dq_strategy()) {
        let m = model();
        let mut d = Data::new(&m);
        let dq0 = dq0 * 0.5;
        let tau = Vector7::zeros();
        let e0 = energy(&m, &mut d, &q0, &dq0);
        let (mut q, mut dq) = (q0, dq0);
        let dt = 1e-4;
        let mut f = |q: &Vector7, dq: &Vector7| forward_dynamics(&m, &mut d, q, dq, &tau).unwrap();
        for _ in 0..1000 {
            let (k1q, k1v) = (dq, f(&q, &dq));
            let (k2q, k2v) = (dq + k1v * (dt / 2.0), f(&(q + k1q * (dt / 2.0)), &(dq + k1v * (dt / 2.0))));
            let (k3q, k3v) = (dq + k2v * (dt / 2.0), f(&(q + k2q * (dt / 2.0)), &(dq + k2v * (dt / 2.0))));
            let (k4q, k4v) = (dq + k3v * dt, f(&(q + k3q * dt), &(dq + k3v * dt)));
            q += (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (dt / 6.0);
            dq += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (dt / 6.0);
        }
        let mut d2 = Data::new(&m);
        let e1 = energy(&m, &mut d2, &q, &dq);
        let kinetic_change = 0.5 * dq.dot(&(d2.mass * dq)) - 0.5 * dq0.dot(&(crba(&m, &mut d2, &q0).unwrap() * dq0));
        prop_assert!((e1 - e0).abs() < 1e-9, "drift {} J (kinetic energy changed by {} J)", e1 - e0, kinetic_change);
        let moved = (q - q0).amax();
        prop_assert!(moved > 1e-3, "the arm should move: {} rad (kinetic energy change {} J)", moved, kinetic_change);
    }
}

/// At q = 0 joints 1, 3 and 5 are collinear (rank 5): both Cartesian inertias report a singular
/// Jacobian instead of returning garbage.
#[test]
fn singular_jacobian_is_an_error() {
    let m = model();
    let t = all_terms(&m, &Vector7::zeros(), &Vector7::zeros());
    for kind in [
        CartesianInertia::Pseudoinverse,
        CartesianInertia::DynamicallyConsistent,
    ] {
        assert_eq!(
            cartesian_inertia(&t, kind),
            Err(PandaError::SingularJacobian)
        );
    }
    let l = t.mass.cholesky().unwrap().l();
    assert_eq!(
        dynamically_consistent_diagonal(&t.jacobian, &l),
        Err(PandaError::SingularJacobian)
    );
}

/// Model data: masses (16.062 kg arm + 0.73 kg hand), the hand merged into link 7 (mass, CoM by
/// hand), the ready-pose TCP against a value computed by hand from the DH table, limits helper.
#[test]
fn model_numbers() {
    let with = Panda::default();
    let without = Panda::gaz2019_without_hand();
    assert!((without.total_mass() - 16.062).abs() < 1e-3);
    assert!((with.total_mass() - without.total_mass() - 0.73).abs() < 1e-12);
    let b7 = with.bodies()[6];
    let l7 = without.links()[6];
    let expected_com =
        (l7.com * l7.mass + Vector3::new(-0.01, 0.0, 0.107 + 0.03) * 0.73) / (l7.mass + 0.73);
    assert!((b7.com - expected_com).amax() < 1e-15);
    // q = 0 is the straight arm: flange at (0.088, 0, 0.333 + 0.316 + 0.384 - 0.107) with z down.
    let mut d = Data::new(&without);
    forward_kinematics(&without, &mut d, &Vector7::zeros()).unwrap();
    assert!((d.tcp.translation.vector - Vector3::new(0.088, 0.0, 0.926)).amax() < 1e-15);
    assert!((d.tcp_rotation.column(2) - Vector3::new(0.0, 0.0, -1.0)).amax() < 1e-15);
    // with the hand the TCP is 0.1034 m further down, rotated by -pi/4 about the flange z axis
    let mut d = Data::new(&with);
    forward_kinematics(&with, &mut d, &Vector7::zeros()).unwrap();
    assert!((d.tcp.translation.vector - Vector3::new(0.088, 0.0, 0.926 - 0.1034)).amax() < 1e-15);
    let ready = Vector7::from(panda::READY_POSE);
    assert!(with.limits.check_position(&ready).is_ok());
    assert!(matches!(
        with.limits.check_position(&Vector7::zeros()),
        Err(PandaError::LimitViolated {
            quantity: "q",
            joint: 3,
            ..
        })
    ));
    assert_eq!(with.limits.clamp_position(&Vector7::zeros())[3], -0.0698);
}

/// The configuration proptest found near pitch = pi/2 (cos(pitch) = 3.3e-4): the pose still
/// rebuilds the TCP transform within the conditioning bound of `pose_round_trip`, and the
/// position exactly.
#[test]
fn pose_round_trip_near_the_rpy_singularity() {
    let m = model();
    let q = Vector7::from_column_slice(&[
        -2.8973,
        -1.0267047936436133,
        1.2177253142598627,
        -1.2545215800874852,
        0.015128459362104163,
        2.321167999715031,
        -1.434716310904006,
    ]);
    let t = all_terms(&m, &q, &Vector7::zeros());
    let c = t.pose[4].cos().abs();
    assert!(c < 1e-3, "cos(pitch) = {c}");
    let back = isometry_from_pose(&t.pose);
    let err = (back.to_homogeneous() - t.tcp.to_homogeneous()).amax();
    assert!(err < 1e-14 + 1e-15 / c, "{err}");
    assert_eq!(back.translation.vector, t.tcp.translation.vector);
}
