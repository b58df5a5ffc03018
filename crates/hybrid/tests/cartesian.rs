//! Cartesian-mode closed loops against a 1-DoF plant: a mass m on a spring wall along z,
//! `m x'' = F_ctrl + F_env`, `F_env = K_env (x_s - x)` for x < x_s (else 0), integrated by RK4
//! with 50 sub-steps per 1 ms controller tick (F_ctrl held over the tick, one tick of delay as
//! in the FMU: the command computed from the state at t acts on [t, t + dt]).

// Tests build parameter sets by mutating the defaults, which reads better than one literal.
#![allow(clippy::field_reassign_with_default)]

use hybrid::{
    Controller, DeltaMode, Inputs, NMode, NStiffness, Outputs, Params, SwitchInit, Vector6,
};

const Z: usize = 2;
const DT: f64 = 1e-3;

struct Wall {
    m: f64,
    x: f64,
    v: f64,
    k_env: f64,
    x_s: f64,
}

impl Wall {
    fn f_env(&self, x: f64) -> f64 {
        if x < self.x_s {
            self.k_env * (self.x_s - x)
        } else {
            0.0
        }
    }
    fn step(&mut self, f: f64, dt: f64) {
        let n = 50;
        let h = dt / n as f64;
        for _ in 0..n {
            let a = |x: f64| (f + self.f_env(x)) / self.m;
            let (x, v) = (self.x, self.v);
            let (k1x, k1v) = (v, a(x));
            let (k2x, k2v) = (v + 0.5 * h * k1v, a(x + 0.5 * h * k1x));
            let (k3x, k3v) = (v + 0.5 * h * k2v, a(x + 0.5 * h * k2x));
            let (k4x, k4v) = (v + h * k3v, a(x + h * k3x));
            self.x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            self.v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
    }
}

/// Setpoint along z moving in and out of the wall: x0 = -5 mm + 10 mm sin(2 pi 0.8 t).
fn setpoint(t: f64) -> (f64, f64, f64) {
    let w = 2.0 * std::f64::consts::PI * 0.8;
    (
        -0.005 + 0.01 * (w * t).sin(),
        0.01 * w * (w * t).cos(),
        -0.01 * w * w * (w * t).sin(),
    )
}

fn inputs(plant: &Wall, t: f64) -> Inputs {
    let (x0, dx0, ddx0) = setpoint(t);
    let mut u = Inputs::default();
    u.x_in[Z] = plant.x;
    u.dx_in[Z] = plant.v;
    u.mx_in[Z] = plant.m;
    u.f_ext[Z] = plant.f_env(plant.x);
    u.x0[Z] = x0;
    u.dx0[Z] = dx0;
    u.ddx0[Z] = ddx0;
    u.k_env[Z] = plant.k_env;
    u
}

fn plant() -> Wall {
    Wall {
        m: 8.0,
        x: 0.004,
        v: 0.0,
        k_env: 2000.0,
        x_s: 0.0,
    }
}

/// Runs `ticks` ticks, calling `each(k, inputs, outputs)` after every tick.
fn run(params: Params, ticks: usize, mut each: impl FnMut(usize, &Inputs, &Outputs)) -> Controller {
    let mut c = Controller::new(params).unwrap();
    let mut p = plant();
    for k in 0..ticks {
        let u = inputs(&p, k as f64 * DT);
        let out = *c.tick(&u, DT).unwrap();
        each(k, &u, &out);
        p.step(out.f_ctrl[Z], DT);
    }
    c
}

fn params_z(n: f64, init: SwitchInit) -> Params {
    let mut p = Params::cartesian();
    p.n_mode = NMode::Fixed;
    p.n_fixed = Vector6::repeat(1.0);
    p.n_fixed[Z] = n;
    p.delta_mode = DeltaMode::Fixed;
    p.switch_init = init;
    p
}

/// n = 1 equals pure impedance: F_ctrl equals eq. 4 evaluated directly from the inputs
/// (reference: the paper's eq. 4 with eq. 23), at every tick, and no DoF ever switches.
#[test]
fn n1_is_pure_impedance() {
    let p = params_z(1.0, SwitchInit::Exact);
    let (md, kd) = (p.md[Z], p.kd[Z]);
    let dd = 2.0 * p.hd[Z] * (kd * md).sqrt();
    let mut contact = 0;
    run(p, 3000, |_, u, o| {
        let m = u.mx_in[Z];
        let e = u.x_in[Z] - u.x0[Z];
        let ev = u.dx_in[Z] - u.dx0[Z];
        let f = m * u.ddx0[Z] - m / md * (kd * e + dd * ev) + (m / md - 1.0) * u.f_ext[Z];
        assert!(
            (o.f_ctrl[Z] - f).abs() <= 1e-12 * f.abs().max(1.0),
            "{} vs {f}",
            o.f_ctrl[Z]
        );
        assert!(o.adm.iter().all(|a| !a));
        assert_eq!(o.n[Z], 1.0);
        if u.f_ext[Z] > 0.0 {
            contact += 1;
        }
    });
    assert!(
        contact > 500,
        "the loop must touch the wall ({contact} ticks)"
    );
}

/// Reference for admittance: eqs. 8-9 implemented here, the virtual state integrated by RK4
/// with 200 sub-steps per tick (F_env held over the tick), started at the measured state.
#[test]
fn n0_is_pure_admittance() {
    let p = params_z(0.0, SwitchInit::Exact);
    let (md, kd, kp, kv) = (p.md[Z], p.kd[Z], p.kp[Z], p.kv[Z]);
    let dd = 2.0 * p.hd[Z] * (kd * md).sqrt();
    let (mut ed, mut ved) = (0.0, 0.0);
    let mut worst = 0.0f64;
    run(p, 3000, |k, u, o| {
        let e = u.x_in[Z] - u.x0[Z];
        let ev = u.dx_in[Z] - u.dx0[Z];
        if k == 0 {
            ed = e;
            ved = ev;
        }
        let f = -kp * (e - ed) - kv * (ev - ved);
        worst = worst.max((o.f_ctrl[Z] - f).abs() / f.abs().max(1.0));
        assert!(o.adm[Z]);
        let x_d = u.x0[Z] + ed;
        assert!((o.x_d()[Z] - x_d).abs() < 1e-9);
        // advance eq. 8 over the tick
        let n = 200;
        let h = DT / n as f64;
        let fe = u.f_ext[Z];
        let acc = |e: f64, v: f64| (fe - dd * v - kd * e) / md;
        for _ in 0..n {
            let (k1e, k1v) = (ved, acc(ed, ved));
            let (k2e, k2v) = (
                ved + 0.5 * h * k1v,
                acc(ed + 0.5 * h * k1e, ved + 0.5 * h * k1v),
            );
            let (k3e, k3v) = (
                ved + 0.5 * h * k2v,
                acc(ed + 0.5 * h * k2e, ved + 0.5 * h * k2v),
            );
            let (k4e, k4v) = (ved + h * k3v, acc(ed + h * k3e, ved + h * k3v));
            ed += h / 6.0 * (k1e + 2.0 * k2e + 2.0 * k3e + k4e);
            ved += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
    });
    println!("n = 0: worst relative difference to eqs. 8-9 (RK4) {worst:.2e}");
    assert!(worst < 1e-9, "worst relative difference {worst}");
}

struct SwitchStats {
    switches: usize,
    worst_f: f64,
    mean_abs_df: f64,
    /// e_d chosen at the first switch.
    first_e_d: f64,
    jumps_vs_kv_dx0: f64,
    /// Mean |rate after - rate before| measured on the closed loop's F_ctrl (backward
    /// differences over one tick on each side of the switch tick).
    mean_measured_df: f64,
}

fn switch_stats(init: SwitchInit, tol: f64) -> SwitchStats {
    let mut p = params_z(0.5, init);
    p.iter_tol = tol;
    p.iter_max = 1000;
    let kv = p.kv[Z];
    let mut s = SwitchStats {
        switches: 0,
        worst_f: 0.0,
        mean_abs_df: 0.0,
        first_e_d: f64::NAN,
        jumps_vs_kv_dx0: 0.0,
        mean_measured_df: 0.0,
    };
    let mut f = vec![];
    let mut sw = vec![];
    run(p, 3000, |k, u, o| {
        f.push(o.f_ctrl[Z]);
        if o.switched[Z] {
            sw.push(k);
        }
        if o.switched[Z] {
            // F_after = F_ADM at the switch tick with the initialised state,
            // F_before_continuation = F_IMP at the same tick and inputs.
            let jump = o.f_ctrl[Z] - o.f_imp[Z];
            assert_eq!(jump, o.f_jump[Z]);
            let scale = o.f_imp[Z].abs().max(1.0);
            if init == SwitchInit::Ott {
                let want = kv * u.dx0[Z];
                s.jumps_vs_kv_dx0 = s
                    .jumps_vs_kv_dx0
                    .max((jump - want).abs() / want.abs().max(scale));
                s.worst_f = s.worst_f.max(jump.abs());
            } else {
                s.worst_f = s.worst_f.max(jump.abs() / scale);
            }
            s.mean_abs_df += o.df_jump[Z].abs();
            if s.switches == 0 {
                s.first_e_d = o.x_d()[Z] - u.x0[Z];
            }
            s.switches += 1;
        }
    });
    s.mean_abs_df /= s.switches as f64;
    let jumps: Vec<f64> = sw
        .iter()
        .filter(|&&k| k >= 1 && k + 1 < f.len())
        .map(|&k| ((f[k + 1] - f[k]) - (f[k] - f[k - 1])).abs() / DT)
        .collect();
    s.mean_measured_df = jumps.iter().sum::<f64>() / jumps.len() as f64;
    s
}

/// With a moving setpoint, at every impedance-to-admittance switch F is continuous to 1e-9
/// relative for algebraic, differential, iterative and exact (reference: F_IMP of eq. 4 at the
/// same tick); Ott's method jumps by exactly Kv dx0 (eqs. 13-14 with dx0 = 0); the F' mismatch
/// (F_ADM' with e_d'' from eq. 8 minus the F_IMP' estimate) is smaller for iterative and exact
/// than for algebraic, and so is the force-rate jump measured on the closed loop.
#[test]
fn continuity_at_switches() {
    let mut df = vec![];
    let mut measured = vec![];
    for init in [
        SwitchInit::Algebraic,
        SwitchInit::Differential,
        SwitchInit::Iterative,
        SwitchInit::Exact,
    ] {
        let s = switch_stats(init, 1e-3);
        assert!(s.switches >= 25, "{init:?}: {} switches", s.switches);
        assert!(s.worst_f <= 1e-9, "{init:?}: F jump {} relative", s.worst_f);
        println!(
            "{init:?}: {} switches, worst |dF|/|F| = {:.2e}, mean |dF'| = {:.3e} N/s (model), {:.3e} N/s (measured)",
            s.switches, s.worst_f, s.mean_abs_df, s.mean_measured_df
        );
        df.push(s.mean_abs_df);
        measured.push(s.mean_measured_df);
    }
    assert!(df[2] < df[0] && df[3] < df[0], "F' mismatch {df:?}");
    assert!(df[3] < 1e-6);
    // the closed loop agrees: the measured force-rate jump is smaller too
    assert!(
        measured[2] < measured[0] && measured[3] < measured[0],
        "{measured:?}"
    );
    let ott = switch_stats(SwitchInit::Ott, 1e-3);
    println!(
        "Ott: {} switches, max |dF| = {:.3} N, |dF - Kv dx0| relative <= {:.2e}, mean |dF'| = {:.3e} N/s (model)",
        ott.switches, ott.worst_f, ott.jumps_vs_kv_dx0, ott.mean_abs_df
    );
    assert!(ott.switches >= 25);
    assert!(ott.jumps_vs_kv_dx0 <= 1e-9);
    assert!(
        ott.worst_f > 5.0,
        "the Ott jump must be visible: max {} N",
        ott.worst_f
    );
}

/// Algorithm 1 approaches the exact pair as iter.tol shrinks (closed loop, first switch):
/// |e_d(iterative) - e_d(exact)| decreases over tol = 1e-1, 1e-3, 1e-6.
#[test]
fn iterative_converges_to_exact() {
    let exact = switch_stats(SwitchInit::Exact, 1e-3).first_e_d;
    let mut last = f64::INFINITY;
    for tol in [1e-1, 1e-3, 1e-6] {
        let e = (switch_stats(SwitchInit::Iterative, tol).first_e_d - exact).abs();
        println!("tol {tol:e}: |e_d - e_d,exact| = {e:.3e} m");
        assert!(e < last, "tol {tol}: {e} !< {last}");
        last = e;
    }
    assert!(last < 1e-9);
}

/// Per-DoF clocks: x switches with delta0 = 30 ms, z with 100 ms (n = 0.5), independently;
/// switches fall on the first tick at or after the nominal instant.
#[test]
fn per_dof_clocks() {
    let mut p = params_z(0.5, SwitchInit::Exact);
    p.n_fixed[0] = 0.5;
    p.delta0[0] = 0.03;
    let mut sx = vec![];
    let mut sz = vec![];
    run(p, 301, |k, _, o| {
        if o.switched[0] {
            sx.push(k);
        }
        if o.switched[Z] {
            sz.push(k);
        }
    });
    assert_eq!(sx, (0..10).map(|i| 15 + 30 * i).collect::<Vec<_>>());
    assert_eq!(sz, vec![50, 150, 250]);
}

/// Evaluation instants in the controller: n (proposed, K_env input ramping) changes only at
/// switch ticks of its DoF, n (ott) only at period starts; delta (inertia, Mx_in changing)
/// only at switch ticks, with the eq. 17 value.
#[test]
fn laws_evaluated_at_switches() {
    for mode in [NMode::Proposed, NMode::Ott] {
        let mut p = Params::cartesian();
        p.n_mode = mode;
        p.delta_mode = DeltaMode::Inertia;
        p.n_stiffness = NStiffness::Input;
        let mut c = Controller::new(p.clone()).unwrap();
        let mut prev: Option<Outputs> = None;
        let mut changes = 0;
        for k in 0..1000 {
            let mut u = Inputs::default();
            u.k_env[Z] = 500.0 + 2.0 * k as f64; // 500 .. 2500 N/m
            u.mx_in[Z] = 2.0 + 0.01 * k as f64; // 2 .. 12 kg
            let o = *c.tick(&u, DT).unwrap();
            if let Some(q) = &prev {
                let adm_changed = q.adm[Z] != o.adm[Z];
                if o.n[Z] != q.n[Z] {
                    changes += 1;
                    assert!(
                        adm_changed,
                        "{mode:?}: n changed without a switch at tick {k}"
                    );
                    if mode == NMode::Ott {
                        assert!(
                            !o.adm[Z],
                            "ott: n changed at an impedance->admittance switch ({k})"
                        );
                    }
                    let want = match mode {
                        NMode::Proposed => ((u.k_env[Z] - 300.0) / 2400.0).clamp(0.0, 1.0),
                        _ => ((u.k_env[Z] - 10.0) / 3190.0).clamp(0.0, 1.0),
                    };
                    assert!((o.n[Z] - want).abs() < 1e-12);
                }
                if o.delta[Z] != q.delta[Z] {
                    assert!(adm_changed, "delta changed without a switch at tick {k}");
                    let want =
                        (0.1 * (u.mx_in[Z] / 8.0).powf(0.68)).clamp(p.delta_min, p.delta_max);
                    assert!((o.delta[Z] - want).abs() < 1e-12);
                }
            }
            prev = Some(o);
        }
        assert!(changes >= 8, "{mode:?}: {changes} changes of n");
    }
}

/// Bump-free tuning: changing Kd, Kp and Kv in the admittance phase moves neither x_d nor
/// x_ref (virtual states are continuous), and with the default gain filter the change of F_ctrl
/// per tick stays at the level of the motion's own (reference: the same run untuned).
#[test]
fn bump_free_tuning() {
    let go = |tune: bool, filter: f64| {
        let mut p = params_z(0.0, SwitchInit::Exact);
        p.gain_filter_tau = filter;
        let mut c = Controller::new(p.clone()).unwrap();
        let mut pl = plant();
        let mut max_df: f64 = 0.0;
        let mut max_dxd: f64 = 0.0;
        let mut last: Option<Outputs> = None;
        for k in 0..1500 {
            if tune && k == 1000 {
                let mut q = p.clone();
                q.kd[Z] = 1500.0;
                q.kp[Z] = 30000.0;
                q.kv[Z] = 300.0;
                c.set_params(q).unwrap();
            }
            let u = inputs(&pl, k as f64 * DT);
            let o = *c.tick(&u, DT).unwrap();
            if let Some(l) = &last
                && (995..=1005).contains(&k)
            {
                max_df = max_df.max((o.f_ctrl[Z] - l.f_ctrl[Z]).abs());
                max_dxd =
                    max_dxd.max(((o.x_d()[Z] - o.x_ref[Z]) - (l.x_d()[Z] - l.x_ref[Z])).abs());
            }
            pl.step(o.f_ctrl[Z], DT);
            last = Some(o);
        }
        (max_df, max_dxd)
    };
    let (df0, dx0) = go(false, 0.05);
    let (df1, dx1) = go(true, 0.05);
    let (df2, _) = go(true, 0.0);
    println!(
        "max |dF| per tick around the change: untuned {df0:.3e}, filtered {df1:.3e}, unfiltered {df2:.3e}"
    );
    assert!(df1 < 3.0 * df0.max(0.05));
    assert!(df2 > df1);
    assert!(dx1 < 10.0 * dx0.max(1e-7));
}

/// Save/restore: a clone, a serde_json and a postcard round trip continue bit-identically.
#[test]
fn state_round_trip() {
    let mut c = Controller::new(params_z(0.5, SwitchInit::Iterative)).unwrap();
    let mut pl = plant();
    for k in 0..120 {
        let u = inputs(&pl, k as f64 * DT);
        let f = c.tick(&u, DT).unwrap().f_ctrl[Z];
        pl.step(f, DT);
    }
    let json = serde_json::to_string(&c).unwrap();
    let mut restored: Controller = serde_json::from_str(&json).unwrap();
    // the binary, non-self-describing format the FMU state uses
    let bytes = postcard::to_allocvec(&c).unwrap();
    let mut restored_bin: Controller = postcard::from_bytes(&bytes).unwrap();
    assert!(restored_bin == c);
    let mut cloned = c.clone();
    assert!(restored == c);
    for k in 120..400 {
        let u = inputs(&pl, k as f64 * DT);
        let a = *c.tick(&u, DT).unwrap();
        let b = *restored.tick(&u, DT).unwrap();
        let d = *cloned.tick(&u, DT).unwrap();
        let e = *restored_bin.tick(&u, DT).unwrap();
        assert_eq!(a, b);
        assert_eq!(a, e);
        assert_eq!(a, d);
        pl.step(a.f_ctrl[Z], DT);
    }
    c.reset();
    assert!(!c.started());
    assert_eq!(c.outputs(), &Outputs::default());
}

/// n.stiffness = estimated in the loop: the on-line estimate (RLS on F = K (x_s - x) - D x')
/// reaches the true K_env = 2000 N/m of the plant within 5 % while the setpoint oscillates
/// into the wall, the proposed n law uses it (eq. 22 at K_hat), and K_hat is held while the
/// mass is off the wall (reference: the plant's K_env).
#[test]
fn estimated_stiffness_in_the_loop() {
    let mut p = params_z(1.0, SwitchInit::Exact);
    p.n_mode = NMode::Proposed;
    p.n_stiffness = NStiffness::Estimated;
    let mut last_contact_k = f64::NAN;
    let mut held_ok = true;
    let mut checked_off = 0;
    run(p, 6000, |k, u, o| {
        if o.contact[Z] {
            last_contact_k = o.k_hat[Z];
        } else if k > 1000 && last_contact_k.is_finite() {
            held_ok &= o.k_hat[Z] == last_contact_k;
            checked_off += 1;
        }
        if k > 3000 && o.contact[Z] && u.f_ext[Z] > 5.0 {
            assert!(
                (o.k_hat[Z] - 2000.0).abs() < 0.05 * 2000.0,
                "t = {} ms: K_hat = {}",
                k,
                o.k_hat[Z]
            );
        }
        if o.switched[Z] {
            assert!((o.n[Z] - ((o.k_hat[Z] - 300.0) / 2400.0).clamp(0.0, 1.0)).abs() < 1e-12);
        }
    });
    assert!(
        held_ok && checked_off > 100,
        "held {held_ok}, {checked_off} ticks off the wall"
    );
}

/// With the derivative low-pass on (deriv.cutoff = 50 Hz) F stays continuous at every switch
/// (continuity does not depend on the x'' and F_IMP' estimates) for every F-continuous method.
#[test]
fn continuity_with_derivative_filter() {
    for init in [
        SwitchInit::Algebraic,
        SwitchInit::Differential,
        SwitchInit::Iterative,
        SwitchInit::Exact,
    ] {
        let mut p = params_z(0.5, init);
        p.deriv_cutoff = 50.0;
        let mut n = 0;
        run(p, 2000, |_, _, o| {
            if o.switched[Z] {
                n += 1;
                assert!(o.f_jump[Z].abs() <= 1e-9 * o.f_imp[Z].abs().max(1.0));
            }
        });
        assert!(n >= 19);
    }
}
