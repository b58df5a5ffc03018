//! Bad parameters and inputs: typed errors naming the parameter or input, never a panic,
//! never a NaN output, state untouched by a rejected tick.

// Tests build parameter sets by mutating the defaults, which reads better than one literal.
#![allow(clippy::field_reassign_with_default)]

use hybrid::{
    Controller, Inputs, NMode, NStiffness, ParamError, Params, RobotMode, SwitchInit, TickError,
    Vector6,
};
use proptest::prelude::*;

fn name_of(e: ParamError) -> String {
    match e {
        ParamError::Invalid { name, .. } => name,
        ParamError::NotTunable { name } => name.to_string(),
    }
}

/// Each rule of `Params::validate` names the INTERFACE.md parameter and carries the value.
#[test]
fn bad_parameters_are_named() {
    type Edit = Box<dyn Fn(&mut Params)>;
    let cases: Vec<(&str, Edit)> = vec![
        ("Kd[3]", Box::new(|p| p.kd[2] = -1.0)),
        ("Md[1]", Box::new(|p| p.md[0] = 0.0)),
        ("hd[6]", Box::new(|p| p.hd[5] = f64::NAN)),
        ("Kp[2]", Box::new(|p| p.kp[1] = f64::INFINITY)),
        ("Kv[4]", Box::new(|p| p.kv[3] = -3.0)),
        ("n.fixed[3]", Box::new(|p| p.n_fixed[2] = 1.5)),
        ("n.fixed[1]", Box::new(|p| p.n_fixed[0] = -0.1)),
        ("delta0[3]", Box::new(|p| p.delta0[2] = 0.0)),
        ("delta.min", Box::new(|p| p.delta_min = 0.0)),
        ("delta.min", Box::new(|p| p.delta_min = 2.0)),
        ("delta.max", Box::new(|p| p.delta_max = f64::NAN)),
        ("m0[3]", Box::new(|p| p.m0[2] = -8.0)),
        ("a[3]", Box::new(|p| p.a[2] = f64::NAN)),
        ("K_min[3]", Box::new(|p| p.k_min[2] = 3000.0)),
        ("K_soft[3]", Box::new(|p| p.k_soft[2] = 3200.0)),
        ("iter.tol", Box::new(|p| p.iter_tol = 0.0)),
        ("iter.step", Box::new(|p| p.iter_step = -1.0)),
        ("iter.max", Box::new(|p| p.iter_max = 0)),
        ("tau.max[5]", Box::new(|p| p.tau_max[4] = 0.0)),
        ("tau.rate_max", Box::new(|p| p.tau_rate_max = -1.0)),
        ("q_ns[7]", Box::new(|p| p.q_ns[6] = f64::NAN)),
        ("nullspace.K", Box::new(|p| p.nullspace_k = -1.0)),
        ("nullspace.D", Box::new(|p| p.nullspace_d = f64::INFINITY)),
        ("deriv.cutoff", Box::new(|p| p.deriv_cutoff = -1.0)),
        (
            "gain.filter_tau",
            Box::new(|p| p.gain_filter_tau = f64::NAN),
        ),
        ("est.lambda", Box::new(|p| p.est_lambda = 1.5)),
        ("est.f_off[3]", Box::new(|p| p.est_f_off[2] = 10.0)),
        ("est.k_lo", Box::new(|p| p.est_k_lo = 1e9)),
        ("est.p0[1]", Box::new(|p| p.est_p0[0] = 0.0)),
    ];
    assert!(Params::default().validate().is_ok());
    assert!(Params::cartesian().validate().is_ok());
    for (name, f) in cases {
        let mut p = Params::default();
        f(&mut p);
        let err = Controller::new(p.clone()).unwrap_err();
        let msg = err.to_string();
        assert_eq!(name_of(err), name, "{msg}");
        assert!(msg.contains(name));
        let mut c = Controller::new(Params::default()).unwrap();
        assert!(c.set_params(p).is_err());
        assert_eq!(c.params(), &Params::default());
    }
}

/// Non-tunable parameters are rejected after the first tick, accepted before it.
#[test]
fn non_tunable_after_start() {
    let mut c = Controller::new(Params::cartesian()).unwrap();
    let mut p = Params::cartesian();
    p.robot_mode = RobotMode::Panda;
    assert!(c.set_params(p.clone()).is_ok());
    c.set_params(Params::cartesian()).unwrap();
    c.tick(&Inputs::default(), 1e-3).unwrap();
    assert_eq!(name_of(c.set_params(p).unwrap_err()), "robot.mode");
    let mut p = Params::cartesian();
    p.cartesian_inertia = hybrid::CartesianInertia::DynamicallyConsistent;
    assert_eq!(name_of(c.set_params(p).unwrap_err()), "cartesian.inertia");
    let mut p = Params::cartesian();
    p.kd[2] = 800.0;
    p.n_mode = NMode::Proposed;
    p.switch_init = SwitchInit::Ott;
    assert!(c.set_params(p).is_ok());
}

/// Non-finite inputs name the input and its 1-based index; dt <= 0 or non-finite is rejected;
/// the controller is unchanged after a rejected tick.
#[test]
fn bad_inputs_are_named_and_harmless() {
    for mode in [RobotMode::Panda, RobotMode::Cartesian] {
        let mut p = Params::default();
        p.robot_mode = mode;
        let mut c = Controller::new(p).unwrap();
        c.tick(&Inputs::default(), 1e-3).unwrap();
        let before = c.clone();
        let mut cases: Vec<(&str, usize, Inputs)> = vec![];
        let mut u = Inputs::default();
        u.f_ext[2] = f64::NAN;
        cases.push(("F_ext", 3, u));
        let mut u = Inputs::default();
        u.x0[5] = f64::INFINITY;
        cases.push(("x0", 6, u));
        let mut u = Inputs::default();
        u.dx0[0] = f64::NEG_INFINITY;
        cases.push(("dx0", 1, u));
        let mut u = Inputs::default();
        u.ddx0[1] = f64::NAN;
        cases.push(("ddx0", 2, u));
        let mut u = Inputs::default();
        u.k_env[2] = f64::NAN;
        cases.push(("K_env", 3, u));
        if mode == RobotMode::Panda {
            let mut u = Inputs::default();
            u.q[6] = f64::NAN;
            cases.push(("q", 7, u));
            let mut u = Inputs::default();
            u.dq[3] = f64::INFINITY;
            cases.push(("dq", 4, u));
        } else {
            let mut u = Inputs::default();
            u.x_in[2] = f64::NAN;
            cases.push(("x_in", 3, u));
            let mut u = Inputs::default();
            u.dx_in[4] = f64::NAN;
            cases.push(("dx_in", 5, u));
            let mut u = Inputs::default();
            u.mx_in[2] = f64::INFINITY;
            cases.push(("Mx_in", 3, u));
        }
        for (name, index, u) in cases {
            match c.tick(&u, 1e-3) {
                Err(TickError::NonFinite {
                    name: n, index: i, ..
                }) => {
                    assert_eq!((n, i), (name, index));
                }
                other => panic!("{name}[{index}]: {other:?}"),
            }
            assert!(c == before, "state changed by a rejected tick ({name})");
        }
        if mode == RobotMode::Cartesian {
            let mut u = Inputs::default();
            u.mx_in[1] = 0.0;
            assert!(matches!(
                c.tick(&u, 1e-3),
                Err(TickError::NonPositive {
                    name: "Mx_in",
                    index: 2,
                    ..
                })
            ));
        }
        for dt in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                c.tick(&Inputs::default(), dt),
                Err(TickError::BadDt(_))
            ));
        }
        assert!(c == before);
    }
}

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => -2.0f64..2.0,
        2 => -1e4f64..1e4,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(0.0),
        1 => -1e300f64..1e300,
    ]
}

fn inputs() -> impl Strategy<Value = Inputs> {
    (
        proptest::collection::vec(any_f64(), 14),
        proptest::collection::vec(any_f64(), 48),
    )
        .prop_map(|(j, c)| Inputs {
            q: hybrid::Vector7::from_fn(|i, _| j[i]),
            dq: hybrid::Vector7::from_fn(|i, _| j[7 + i]),
            f_ext: Vector6::from_fn(|i, _| c[i]),
            x0: Vector6::from_fn(|i, _| c[6 + i]),
            dx0: Vector6::from_fn(|i, _| c[12 + i]),
            ddx0: Vector6::from_fn(|i, _| c[18 + i]),
            k_env: Vector6::from_fn(|i, _| c[24 + i] * 1000.0),
            x_in: Vector6::from_fn(|i, _| c[30 + i]),
            dx_in: Vector6::from_fn(|i, _| c[36 + i]),
            mx_in: Vector6::from_fn(|i, _| c[42 + i].abs() + 0.01),
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// Random input sequences (incl. NaN, infinities, huge values) in both modes and with every
    /// initialisation: ticks either succeed with finite outputs or fail with a typed error;
    /// outputs are never NaN (nor infinite).
    #[test]
    fn never_nan(seq in proptest::collection::vec(inputs(), 1..12), mode in 0usize..2, init in 0usize..5, est in any::<bool>()) {
        let mut p = Params::default();
        p.robot_mode = if mode == 0 { RobotMode::Panda } else { RobotMode::Cartesian };
        p.switch_init = [SwitchInit::Ott, SwitchInit::Algebraic, SwitchInit::Differential, SwitchInit::Iterative, SwitchInit::Exact][init];
        p.n_mode = NMode::Proposed;
        p.n_stiffness = if est { NStiffness::Estimated } else { NStiffness::Input };
        p.delta0 = Vector6::repeat(0.004);
        p.delta_min = 0.001;
        let mut c = Controller::new(p).unwrap();
        for u in &seq {
            let _ = c.tick(u, 1e-3);
            let o = c.outputs();
            let (x, x_d) = (o.x(), o.x_d());
            let all = o.tau.iter().chain(o.f_ctrl.iter()).chain(o.n.iter()).chain(o.delta.iter())
                .chain(x.iter()).chain(x_d.iter()).chain(o.x_ref.iter()).chain(o.p.iter())
                .chain(o.mx.iter()).chain(o.k_hat.iter()).chain(o.f_imp.iter());
            for v in all {
                prop_assert!(v.is_finite());
            }
        }
    }
}
