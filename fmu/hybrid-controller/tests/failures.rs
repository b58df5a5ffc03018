//! Clear failure of the shipped HybridController.fmu through its C ABI: every invalid
//! parameter (at fmi2Set* when outside its declared range, at fmi2ExitInitializationMode or
//! at the next fmi2DoStep when only the combination is invalid) and every non-finite input
//! returns fmi2Error with a logged message naming the variable and the value, and no output
//! ever becomes NaN. The references: the variable table's ranges and the parameter rules of
//! the paper (K_min < K_max for eq. 22, delta.min <= delta.max for eq. 17).

use std::sync::OnceLock;

use fmi2_slave::conformance::{ERROR, Fmu, Instance, OK, Scalar};

/// Settings, and the strings the error message must contain.
type Case<'a> = (&'a [(&'a str, Scalar)], &'a [&'a str]);
use hybrid_controller::HybridController;

fn fmu() -> &'static Fmu<HybridController> {
    static FMU: OnceLock<Fmu<HybridController>> = OnceLock::new();
    FMU.get_or_init(Fmu::built)
}

/// An initialized instance after one tick at the defaults.
fn stepped() -> Instance<'static, HybridController> {
    let inst = fmu().instance("failures");
    inst.initialize(&[]);
    assert_eq!(inst.step(0.0, 1e-3), OK, "{:?}", inst.messages());
    inst
}

/// `Kd[3]` = -1 is outside the declared range (min 1e-9): refused at fmi2SetReal before,
/// during and after initialization, naming the variable and the value.
#[test]
fn out_of_range_parameters_fail_at_set() {
    let cases: &[(&str, Scalar, &str)] = &[
        (
            "Kd[3]",
            Scalar::Real(-1.0),
            "`Kd[3]` = -1 rejected: below its minimum",
        ),
        (
            "Md[1]",
            Scalar::Real(0.0),
            "`Md[1]` = 0 rejected: below its minimum",
        ),
        (
            "n.fixed[3]",
            Scalar::Real(1.5),
            "`n.fixed[3]` = 1.5 rejected: above its maximum 1",
        ),
        (
            "est.lambda",
            Scalar::Real(2.0),
            "`est.lambda` = 2 rejected: above its maximum 1",
        ),
        (
            "iter.max",
            Scalar::Integer(0),
            "`iter.max` = 0 rejected: below its minimum 1",
        ),
        (
            "tau.rate_max",
            Scalar::Real(f64::INFINITY),
            "`tau.rate_max` = inf rejected",
        ),
        (
            "n.mode",
            Scalar::Integer(4),
            "`n.mode` = 4 rejected: not an item of enumeration NMode",
        ),
    ];
    for (name, value, needle) in cases {
        for phase in 0..3 {
            let inst = match phase {
                0 => fmu().instance("range"),
                1 => {
                    let i = fmu().instance("range");
                    i.enter_initialization(0.0, None);
                    i
                }
                _ => stepped(),
            };
            let status = inst.set(name, value.clone());
            inst.expect(status, ERROR, &[needle]);
            if phase == 2 {
                inst.assert_outputs_finite();
            }
        }
    }
}

/// Combinations the table cannot express fail at fmi2ExitInitializationMode, naming the
/// parameter and the value.
#[test]
fn invalid_parameter_combinations_fail_exit_initialization() {
    let cases: &[Case] = &[
        (
            &[("K_min[3]", Scalar::Real(3000.0))],
            &["K_min[3] = 3000", "must be < K_max"],
        ),
        (
            &[("K_min[3]", Scalar::Real(2700.0))],
            &["K_min[3] = 2700", "must be < K_max"],
        ),
        (
            &[("K_soft[1]", Scalar::Real(5000.0))],
            &["K_soft[1] = 5000", "must be < K_stiff"],
        ),
        (
            &[("delta.min", Scalar::Real(2.0))],
            &["delta.min = 2", "must be <= delta.max"],
        ),
        (
            &[("est.f_off[2]", Scalar::Real(1e6))],
            &["est.f_off[2] = 1000000", "must be <= est.f_on"],
        ),
    ];
    for (settings, needles) in cases {
        let inst = fmu().instance("combination");
        inst.enter_initialization(0.0, None);
        inst.set_all(settings);
        let status = inst.exit_initialization();
        let msg = inst.expect(status, ERROR, needles);
        assert!(msg.starts_with("fmi2ExitInitializationMode"), "{msg}");
        let status = inst.step(0.0, 1e-3);
        inst.expect(status, ERROR, &["not allowed in state Error"]);
        inst.assert_outputs_finite();
    }
}

/// A tunable parameter changed between steps to a value the controller rejects
/// (K_min[3] above K_max[3]): the set succeeds (the value is in its declared range), the
/// next fmi2DoStep returns fmi2Error naming it; the outputs stay those of the last tick.
#[test]
fn invalid_tuning_between_steps_fails_the_next_step() {
    let inst = stepped();
    let before = inst.sample();
    assert_eq!(inst.set("K_min[3]", 5000.0), OK);
    let status = inst.step(1e-3, 1e-3);
    inst.expect(
        status,
        ERROR,
        &["fmi2DoStep", "K_min[3] = 5000", "must be < K_max"],
    );
    inst.assert_outputs_finite();
    assert_eq!(inst.sample(), before);
}

/// robot.mode and cartesian.inertia are fixed: refused after initialization.
#[test]
fn fixed_parameters_are_refused_after_initialization() {
    for (name, value) in [("robot.mode", 2), ("cartesian.inertia", 2)] {
        let inst = stepped();
        let status = inst.set(name, value);
        inst.expect(status, ERROR, &[&format!("`{name}`"), "fixed parameter"]);
        inst.assert_outputs_finite();
    }
}

/// `F_ext[1]` = NaN: refused at fmi2SetReal with the name and value; fmi2DoStep afterwards
/// returns fmi2Error; the outputs stay the finite ones of the last tick (fmi2Get* works in
/// the Error state).
#[test]
fn nan_force_is_an_error_and_outputs_stay_finite() {
    let inst = stepped();
    let before = inst.sample();
    let status = inst.set("F_ext[1]", f64::NAN);
    inst.expect(status, ERROR, &["`F_ext[1]` = NaN", "not a finite number"]);
    let status = inst.step(1e-3, 1e-3);
    inst.expect(status, ERROR, &["fmi2DoStep"]);
    inst.assert_outputs_finite();
    assert_eq!(inst.sample(), before);
}

/// In Cartesian mode a non-positive inertia input is refused by the tick, naming it.
#[test]
fn non_positive_cartesian_inertia_fails_the_step() {
    let inst = fmu().instance("cartesian");
    inst.initialize(&[("robot.mode", Scalar::Integer(2))]);
    assert_eq!(inst.step(0.0, 1e-3), OK, "{:?}", inst.messages());
    inst.set_reals(&[("Mx_in[3]", 0.0)]);
    let status = inst.step(1e-3, 1e-3);
    inst.expect(
        status,
        ERROR,
        &["fmi2DoStep", "Mx_in[3] = 0", "must be > 0"],
    );
    inst.assert_outputs_finite();
}
