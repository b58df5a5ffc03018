//! Panda-mode closed loops: the controller drives `panda::forward_dynamics` (Gaz et al. model
//! with the hand, no friction) with `tau + J^T F_env`, against a horizontal wall 5 cm below the
//! initial TCP (K_env = 5000 N/m, D_env = 20 N s/m, unilateral). The plant is integrated by
//! semi-implicit (symplectic) Euler with 10 sub-steps per 1 ms tick, tau held over the tick.

// Tests build parameter sets by mutating the defaults, which reads better than one literal.
#![allow(clippy::field_reassign_with_default)]

use hybrid::{Controller, DeltaMode, Inputs, NMode, Outputs, Params, SwitchInit, Vector6, Vector7};
use panda::{Data, Panda};

const DT: f64 = 1e-3;
const K_ENV: f64 = 5000.0;
const D_ENV: f64 = 20.0;

struct Arm {
    model: Panda,
    data: Data,
    q: Vector7,
    dq: Vector7,
    z_s: f64,
}

impl Arm {
    fn new() -> Arm {
        let model = Panda::gaz2019();
        let mut data = Data::new(&model);
        let q = Vector7::from_column_slice(&panda::READY_POSE);
        panda::compute_all_terms(&model, &mut data, &q, &Vector7::zeros()).unwrap();
        let z_s = data.pose[2] - 0.05;
        Arm {
            model,
            data,
            q,
            dq: Vector7::zeros(),
            z_s,
        }
    }

    /// Contact wrench at the current state (and fills the kinematics).
    fn wrench(&mut self) -> Vector6<f64> {
        panda::compute_all_terms(&self.model, &mut self.data, &self.q, &self.dq).unwrap();
        let z = self.data.pose[2];
        let vz = self.data.twist[2];
        let mut f = Vector6::zeros();
        if z < self.z_s {
            f[2] = (K_ENV * (self.z_s - z) - D_ENV * vz).max(0.0);
        }
        f
    }

    fn step(&mut self, tau: &Vector7) {
        let n = 10;
        let h = DT / n as f64;
        for _ in 0..n {
            let f = self.wrench();
            let tau_total = tau + self.data.jacobian.transpose() * f;
            let ddq =
                panda::forward_dynamics(&self.model, &mut self.data, &self.q, &self.dq, &tau_total)
                    .unwrap();
            self.dq += ddq * h;
            self.q += self.dq * h;
        }
    }
}

/// Quintic (minimum-jerk) blend from a to b over [0, T]: (value, rate, acceleration).
fn quintic(a: f64, b: f64, t_end: f64, t: f64) -> (f64, f64, f64) {
    let s = (t / t_end).clamp(0.0, 1.0);
    let d = b - a;
    if t >= t_end {
        return (b, 0.0, 0.0);
    }
    let p = 10.0 * s.powi(3) - 15.0 * s.powi(4) + 6.0 * s.powi(5);
    let dp = (30.0 * s.powi(2) - 60.0 * s.powi(3) + 30.0 * s.powi(4)) / t_end;
    let ddp = (60.0 * s - 180.0 * s.powi(2) + 120.0 * s.powi(3)) / (t_end * t_end);
    (a + d * p, d * dp, d * ddp)
}

struct Run {
    outputs: Vec<Outputs>,
    f_env: Vec<f64>,
    arm: Arm,
}

/// Setpoint: the initial pose, z moving by a quintic to `depth` below the wall in 1 s.
fn run(
    params: Params,
    ticks: usize,
    depth: f64,
    check: impl FnMut(&Arm, &Inputs, &Outputs),
) -> Run {
    run_k(params, ticks, depth, K_ENV, check)
}

/// [`run`] with the K_env input (the n law's stiffness) given separately from the wall's.
fn run_k(
    params: Params,
    ticks: usize,
    depth: f64,
    k_input: f64,
    mut check: impl FnMut(&Arm, &Inputs, &Outputs),
) -> Run {
    let mut arm = Arm::new();
    let pose0 = arm.data.pose;
    let mut c = Controller::new(params).unwrap();
    let mut outs = vec![];
    let mut fz = vec![];
    for k in 0..ticks {
        let t = k as f64 * DT;
        let f = arm.wrench();
        let (z0, dz0, ddz0) = quintic(pose0[2], arm.z_s - depth, 1.0, t);
        let mut u = Inputs {
            q: arm.q,
            dq: arm.dq,
            f_ext: f,
            x0: pose0,
            ..Inputs::default()
        };
        u.x0[2] = z0;
        u.dx0[2] = dz0;
        u.ddx0[2] = ddz0;
        u.k_env[2] = k_input;
        let o = *c.tick(&u, DT).unwrap();
        check(&arm, &u, &o);
        arm.step(&o.tau);
        fz.push(f[2]);
        outs.push(o);
    }
    Run {
        outputs: outs,
        f_env: fz,
        arm,
    }
}

fn impedance_params() -> Params {
    let mut p = Params::default();
    p.n_mode = NMode::Fixed;
    p.n_fixed = Vector6::repeat(1.0);
    p
}

/// Pure impedance (n = 1) against the wall settles at the force of two springs in series,
/// F = Kd K_env d / (Kd + K_env) (reference: the static solution of eq. 1 with the wall), with
/// the null space stable (joint velocities decay, posture error bounded); F_ctrl equals eq. 4
/// evaluated in the test with panda's Mx (eq. 5, and the dynamically consistent option) and J'q'.
#[test]
fn impedance_settles_at_series_spring_force() {
    for kind in [
        panda::CartesianInertia::Pseudoinverse,
        panda::CartesianInertia::DynamicallyConsistent,
    ] {
        impedance_settles(kind);
    }
}

fn impedance_settles(kind: panda::CartesianInertia) {
    let mut p = impedance_params();
    p.cartesian_inertia = kind;
    let (md, kd) = (p.md, p.kd);
    let dd = Vector6::from_fn(|i, _| 2.0 * p.hd[i] * (kd[i] * md[i]).sqrt());
    let depth = 0.02;
    let mut checked = 0;
    let r = run(p, 3000, depth, |arm, u, o| {
        // eq. 4 directly (full Mx, minus Mx J'q')
        let d = &arm.data;
        let mx = panda::cartesian_inertia(d, kind).unwrap();
        // orientation error by quaternions: log(q q0^-1), angle 2 atan2(|v|, w)
        let q0 = nalgebra::UnitQuaternion::from_euler_angles(u.x0[3], u.x0[4], u.x0[5]);
        let qe = d.tcp.rotation * q0.inverse();
        let (w, v) = if qe.w < 0.0 {
            (-qe.w, -qe.imag())
        } else {
            (qe.w, qe.imag())
        };
        let rot = if v.norm() > 0.0 {
            v * (2.0 * v.norm().atan2(w) / v.norm())
        } else {
            v
        };
        let t = d.tcp.translation.vector;
        let e = Vector6::new(
            t[0] - u.x0[0],
            t[1] - u.x0[1],
            t[2] - u.x0[2],
            rot[0],
            rot[1],
            rot[2],
        );
        let ev = d.twist - u.dx0;
        let inv_md = Vector6::from_fn(|i, _| 1.0 / md[i]);
        let ke = Vector6::from_fn(|i, _| kd[i] * e[i] + dd[i] * ev[i]);
        let m_md = mx * nalgebra::Matrix6::from_diagonal(&inv_md);
        let f = mx * u.ddx0 - m_md * ke + (m_md - nalgebra::Matrix6::identity()) * u.f_ext
            - mx * d.jdot_qdot;
        assert!(
            (o.f_ctrl - f).norm() <= 1e-12 * f.norm().max(1.0),
            "{} vs {}",
            o.f_ctrl,
            f
        );
        checked += 1;
    });
    assert_eq!(checked, 3000);
    let want = 500.0 * K_ENV * depth / (500.0 + K_ENV);
    let f_end = *r.f_env.last().unwrap();
    println!("{kind:?}: settled contact force {f_end:.5} N, predicted {want:.5} N");
    assert!((f_end - want).abs() < 0.005 * want, "{f_end} vs {want}");
    assert!(
        r.arm.dq.norm() < 1e-3,
        "joint velocities {}",
        r.arm.dq.norm()
    );
    let posture = (r.arm.q - Vector7::from_column_slice(&panda::READY_POSE)).norm();
    assert!(posture < 0.3, "posture error {posture}");
    assert!(
        r.outputs
            .iter()
            .all(|o| o.tau.iter().all(|t| t.is_finite()))
    );
    // x_ref tracks: in steady state p = x - x_ref is small
    let o = r.outputs.last().unwrap();
    // (rotations: the paper's Md = 10 kg m^2, Kd = 50 N m/rad settle slowly, tau ~ 0.45 s)
    assert!(o.p.fixed_rows::<3>(0).norm() < 1e-4, "p = {}", o.p);
    assert!(o.p.fixed_rows::<3>(3).norm() < 5e-3, "p = {}", o.p);
}

/// Hybrid on z with full-Mx coupling (panda mode, exact initialisation, moving setpoint):
/// at every impedance-to-admittance switch the z component of F is continuous to 1e-9
/// relative (reference: F_IMP,z of eq. 4 at the same tick), and the loop stays bounded.
#[test]
fn hybrid_z_is_continuous_and_stable() {
    for init in [SwitchInit::Exact, SwitchInit::Differential] {
        let mut p = impedance_params();
        p.n_fixed[2] = 0.5;
        p.delta_mode = DeltaMode::Inertia;
        p.switch_init = init;
        let mut switches = 0;
        let r = run(p, 2500, 0.02, |_, _, o| {
            if o.switched[2] {
                switches += 1;
                let jump = o.f_ctrl[2] - o.f_imp[2];
                assert!(
                    jump.abs() <= 1e-9 * o.f_imp[2].abs().max(1.0),
                    "{init:?}: jump {jump}"
                );
            }
        });
        assert!(switches > 10, "{switches}");
        let fz: Vec<f64> = r.f_env[2000..].to_vec();
        let mean = fz.iter().sum::<f64>() / fz.len() as f64;
        println!("{init:?}: {switches} switches, mean contact force in the last 0.5 s {mean:.3} N");
        assert!(mean > 5.0 && mean < 15.0);
        assert!(r.arm.dq.norm() < 0.05);
    }
}

/// Pure admittance on the translations (n = 0; rotations in impedance, the default
/// `switch_dofs`) settles at the force of three springs in series, Kd, Kp (inner loop) and K_env:
/// F = K_eff K_env d / (K_eff + K_env), K_eff = Kd Kp / (Kd + Kp) (reference: the statics of
/// eqs. 8-9 with the wall).
#[test]
fn translational_admittance_settles() {
    let mut p = impedance_params();
    p.n_fixed = Vector6::repeat(0.0);
    let depth = 0.02;
    let r = run(p, 3000, depth, |_, _, o| {
        assert_eq!(o.adm, [true, true, true, false, false, false]);
    });
    let k_eff = 500.0 * 10000.0 / (500.0 + 10000.0);
    let want = k_eff * K_ENV * depth / (k_eff + K_ENV);
    let f_end = *r.f_env.last().unwrap();
    println!("admittance: settled contact force {f_end:.5} N, predicted {want:.5} N");
    assert!((f_end - want).abs() < 0.005 * want, "{f_end} vs {want}");
    assert!(r.arm.dq.norm() < 1e-3);
    assert_eq!(r.outputs.last().unwrap().tau_saturated, 0);
}

/// The paper's two controllers in panda mode on z (the other translations switch too, with
/// K_env = 0 there: n = 0, admittance): the standard one (fixed delta, Ott's n law, Ott's
/// initialisation) and the improved one (eq. 17 delta, eq. 22 n, Algorithm 1), with the n-law
/// stiffness input at 1500 N/m (n ~ 0.5). Both stay bounded without torque saturation and settle
/// between the admittance and impedance contact forces (reference: the two static solutions).
#[test]
fn paper_controllers_are_stable() {
    let cases = [
        ("standard", DeltaMode::Fixed, NMode::Ott, SwitchInit::Ott),
        (
            "improved",
            DeltaMode::Inertia,
            NMode::Proposed,
            SwitchInit::Iterative,
        ),
    ];
    let depth = 0.02;
    let f_imp = 500.0 * K_ENV * depth / (500.0 + K_ENV);
    let k_eff = 500.0 * 10000.0 / 10500.0;
    let f_adm = k_eff * K_ENV * depth / (k_eff + K_ENV);
    for (name, dm, nm, init) in cases {
        let mut p = Params::default();
        p.delta_mode = dm;
        p.n_mode = nm;
        p.switch_init = init;
        let mut switches = 0;
        let r = run_k(p, 3000, depth, 1500.0, |_, _, o| {
            switches += o.switched[2] as usize;
            assert!(o.n[2] > 0.4 && o.n[2] < 0.6, "n_z = {}", o.n[2]);
        });
        let last = &r.f_env[2500..];
        let mean = last.iter().sum::<f64>() / last.len() as f64;
        println!(
            "{name}: {switches} switches on z, mean contact force {mean:.4} N (admittance {f_adm:.4}, impedance {f_imp:.4})"
        );
        assert!(switches > 20);
        assert!(mean > 0.98 * f_adm && mean < 1.02 * f_imp, "{name}: {mean}");
        assert!(r.arm.dq.norm() < 0.05);
        assert_eq!(r.outputs.last().unwrap().tau_saturated, 0);
    }
}

/// The torque limits act on the command without gravity and g(q) is added last, so
/// `output.gravity = false` plus g(q) added by the plant (a Franka) equals
/// `output.gravity = true` bit for bit, also while the rate limiter and the saturation act
/// (a 2 cm setpoint step makes the first ticks rate-limited).
#[test]
fn gravity_in_the_output_is_added_after_the_limits() {
    let model = Panda::gaz2019();
    let mut data = Data::new(&model);
    let mut with = Controller::new(Params::default()).unwrap();
    let mut without = Controller::new(Params {
        output_gravity: false,
        ..Params::default()
    })
    .unwrap();
    let mut u = Inputs::default();
    panda::compute_all_terms(&model, &mut data, &u.q, &u.dq).unwrap();
    u.x0 = data.pose;
    u.x0[2] -= 0.02;
    let mut limited = 0;
    for k in 0..50 {
        u.q[0] = 0.001 * k as f64;
        u.dq[3] = 0.01 * (k as f64).sin();
        panda::compute_all_terms(&model, &mut data, &u.q, &u.dq).unwrap();
        let a = *with.tick(&u, DT).unwrap();
        let b = *without.tick(&u, DT).unwrap();
        assert_eq!(a.tau, b.tau + data.gravity, "tick {k}");
        limited = a.tau_rate_limited;
    }
    assert!(limited > 0, "the test exercises the rate limiter");
}

/// Before the first tick the controller outputs the hold command: tau = g(q) (eq. 3 with
/// F_CTRL = 0 at rest), or 0 when the plant adds gravity; the first tick's torque change is
/// rate-limited from it.
#[test]
fn initial_outputs_hold_the_arm() {
    let model = Panda::gaz2019();
    let mut data = Data::new(&model);
    let u = Inputs::default();
    panda::compute_all_terms(&model, &mut data, &u.q, &u.dq).unwrap();
    let mut c = Controller::new(Params::default()).unwrap();
    let out = *c.initial_outputs(&u).unwrap();
    assert_eq!(out.tau, data.gravity);
    assert_eq!(out.x(), data.pose);
    let mut c0 = Controller::new(Params {
        output_gravity: false,
        ..Params::default()
    })
    .unwrap();
    assert_eq!(c0.initial_outputs(&u).unwrap().tau, Vector7::zeros());
    // a far setpoint: the first tick moves each joint torque by at most tau.rate_max * dt
    let mut far = u.clone();
    far.x0 = data.pose;
    far.x0[2] -= 0.05;
    let first = c.tick(&far, DT).unwrap();
    let step = (first.tau - out.tau).amax();
    assert!(step <= 1000.0 * DT + 1e-12, "{step}");
}

/// `x`, converted when asked from the tick's TCP transform, is the pose of the model's
/// forward kinematics at the tick's joints (`panda::compute_all_terms`, an evaluation of its
/// own), bit for bit, over ticks that move the arm.
#[test]
fn x_after_a_tick_is_the_pose_of_the_ticks_joints() {
    let model = Panda::gaz2019();
    let mut data = Data::new(&model);
    let mut c = Controller::new(Params::default()).unwrap();
    let mut u = Inputs::default();
    for k in 0..50 {
        u.q[1] += 1e-3;
        u.dq[3] = 0.01 * k as f64;
        c.tick(&u, DT).unwrap();
        panda::compute_all_terms(&model, &mut data, &u.q, &u.dq).unwrap();
        assert_eq!(c.outputs().x(), data.pose, "tick {k}");
    }
}
