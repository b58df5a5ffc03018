//! Clear failure of the shipped PandaEnvironment.fmu through its C ABI: every invalid
//! parameter, input or diverging step returns fmi2Error with a logged message that names the
//! variable and the value, and no output ever becomes NaN. The references: the joint limits
//! of the Panda (Franka's datasheet, via `panda::Limits`), the variable table's ranges and
//! the plant's divergence bound (50x the velocity limit).

use std::sync::OnceLock;

use fmi2_slave::conformance::{ERROR, Fmu, Instance, OK, Scalar};

/// Settings, and the strings the error message must contain.
type Case<'a> = (&'a [(&'a str, Scalar)], &'a [&'a str]);
use panda_environment::PandaEnvironment;

fn fmu() -> &'static Fmu<PandaEnvironment> {
    static FMU: OnceLock<Fmu<PandaEnvironment>> = OnceLock::new();
    FMU.get_or_init(Fmu::built)
}

/// An instance in initialization mode with `settings` set (each must be accepted).
fn in_init(settings: &[(&str, Scalar)]) -> Instance<'static, PandaEnvironment> {
    let inst = fmu().instance("failures");
    inst.enter_initialization(0.0, None);
    inst.set_all(settings);
    inst
}

/// Parameters the table accepts but the plant rejects at fmi2ExitInitializationMode, with
/// the parameter and value in the message.
#[test]
fn invalid_parameters_fail_exit_initialization() {
    let cases: &[Case] = &[
        // Joint 4 of the Panda lies in [-3.0718, -0.0698] rad.
        (
            &[("q_init[4]", Scalar::Real(0.5))],
            &["q_init[4] = 0.5", "joint limits"],
        ),
        (
            &[("q_init[1]", Scalar::Real(-3.0))],
            &["q_init[1] = -3", "joint limits"],
        ),
        // A decreasing profile abscissa.
        (
            &[
                ("env.points", Scalar::Integer(3)),
                ("env.s[1]", Scalar::Real(0.0)),
                ("env.s[2]", Scalar::Real(2.0)),
                ("env.s[3]", Scalar::Real(1.0)),
            ],
            &["env.s[3] = 1", "non-decreasing"],
        ),
    ];
    for (settings, needles) in cases {
        let inst = in_init(settings);
        let status = inst.exit_initialization();
        let msg = inst.expect(status, ERROR, needles);
        assert!(msg.starts_with("fmi2ExitInitializationMode"), "{msg}");
        // Error state: fmi2DoStep refused, outputs readable and finite.
        let status = inst.step(0.0, 1e-3);
        inst.expect(status, ERROR, &["not allowed in state Error"]);
        inst.assert_outputs_finite();
    }
}

/// Values outside a variable's declared range are refused at fmi2Set*, before and during
/// initialization, naming the variable and the value.
#[test]
fn out_of_range_parameters_fail_at_set() {
    let cases: &[(&str, Scalar, &str)] = &[
        (
            "env.points",
            Scalar::Integer(0),
            "`env.points` = 0 rejected: below its minimum 1",
        ),
        (
            "env.points",
            Scalar::Integer(17),
            "`env.points` = 17 rejected: above its maximum 16",
        ),
        (
            "mass",
            Scalar::Real(0.0),
            "`mass` = 0 rejected: below its minimum",
        ),
        (
            "mass",
            Scalar::Real(-1.0),
            "`mass` = -1 rejected: below its minimum",
        ),
        (
            "solver.substeps",
            Scalar::Integer(0),
            "`solver.substeps` = 0 rejected: below its minimum 1",
        ),
        (
            "env.K[2]",
            Scalar::Real(-5.0),
            "`env.K[2]` = -5 rejected: below its minimum 0",
        ),
        ("env.D", Scalar::Real(-1.0), "`env.D` = -1 rejected"),
        (
            "sensor.cutoff",
            Scalar::Real(f64::NAN),
            "`sensor.cutoff` = NaN rejected",
        ),
        (
            "robot.mode",
            Scalar::Integer(3),
            "`robot.mode` = 3 rejected: not an item of enumeration PlantMode",
        ),
    ];
    for (name, value, needle) in cases {
        for in_init_mode in [false, true] {
            let inst = fmu().instance("range");
            if in_init_mode {
                inst.enter_initialization(0.0, None);
            }
            let status = inst.set(name, value.clone());
            inst.expect(status, ERROR, &[needle]);
        }
    }
}

/// Fixed parameters cannot change after initialization.
#[test]
fn fixed_parameters_are_refused_after_initialization() {
    let inst = fmu().instance("fixed");
    inst.initialize(&[]);
    let status = inst.set("robot.mode", 2);
    inst.expect(status, ERROR, &["`robot.mode`", "fixed parameter"]);
    let inst = fmu().instance("fixed");
    inst.initialize(&[]);
    let status = inst.set("mass", 2.0);
    inst.expect(status, ERROR, &["`mass`", "fixed parameter"]);
}

/// `tau[3]` = NaN: refused at fmi2SetReal with the name and value; fmi2DoStep afterwards
/// is refused, and the outputs stay the finite ones of the last good step.
#[test]
fn nan_torque_is_an_error_and_outputs_stay_finite() {
    let inst = fmu().instance("nan");
    inst.initialize(&[]);
    assert_eq!(inst.step(0.0, 1e-3), OK);
    let before = inst.sample();
    let status = inst.set("tau[3]", f64::NAN);
    inst.expect(status, ERROR, &["`tau[3]` = NaN", "not a finite number"]);
    let status = inst.step(1e-3, 1e-3);
    inst.expect(status, ERROR, &["fmi2DoStep"]);
    inst.assert_outputs_finite();
    assert_eq!(inst.sample(), before);
}

/// `tau[7]` = 1e5 N.m on the wrist (joint 7's inertia is about 0.01 kg m2): the first
/// step takes dq[7] far beyond 50x its velocity limit of 2.61 rad/s. fmi2DoStep
/// returns fmi2Error naming dq[7]; the outputs stay finite (those of the last good step).
#[test]
fn diverging_integration_is_an_error_naming_the_joint() {
    let inst = fmu().instance("diverge");
    inst.initialize(&[]);
    assert_eq!(inst.step(0.0, 1e-3), OK);
    let before = inst.sample();
    inst.set_reals(&[("tau[7]", 1e5)]);
    let status = inst.step(1e-3, 1e-3);
    let msg = inst.expect(
        status,
        ERROR,
        &["diverged", "dq[7]", "beyond physical bounds"],
    );
    assert!(msg.starts_with("fmi2DoStep(0.001, 0.001)"), "{msg}");
    inst.assert_outputs_finite();
    assert_eq!(inst.sample(), before);
    let dq7 = inst.real("dq[7]");
    assert!(dq7.abs() < 2.61, "dq[7] = {dq7}");
}

/// The point mass driven by a huge force leaves its physical bounds (|vz| > 1 km/s) and
/// the step fails naming x[3].
#[test]
fn diverging_point_mass_is_an_error() {
    let inst = fmu().instance("diverge-mass");
    inst.initialize(&[
        ("robot.mode", Scalar::Integer(2)),
        ("mass", Scalar::Real(1.0)),
    ]);
    assert_eq!(inst.step(0.0, 1e-3), OK);
    inst.set_reals(&[("F_ctrl[3]", 1e9)]);
    let status = inst.step(1e-3, 1e-3);
    inst.expect(status, ERROR, &["diverged", "x[3]"]);
    inst.assert_outputs_finite();
}

/// Parameters inside their declared ranges whose forces overflow f64 never show up as a
/// non-finite output: a surface 1e308 m above the TCP fails fmi2ExitInitializationMode
/// naming `F_ext[3]`; a sensor noise of 1e308 N fails initialization or a later step naming
/// the `F_ext` element that overflowed (which one depends on the seed). Before the plant's
/// output check, both returned fmi2OK with inf or NaN in F_ext.
#[test]
fn overflowing_forces_are_an_error_not_a_non_finite_output() {
    let inst = in_init(&[("env.offset", Scalar::Real(1e308))]);
    let status = inst.exit_initialization();
    inst.expect(status, ERROR, &["output F_ext[3] = inf", "is not finite"]);
    inst.assert_outputs_finite();

    let (mut at_init, mut at_step) = (0, 0);
    for seed in 0..6 {
        let inst = in_init(&[
            ("sensor.noise", Scalar::Real(1e308)),
            ("sensor.cutoff", Scalar::Real(50.0)),
            ("sensor.seed", Scalar::Integer(seed)),
        ]);
        let status = inst.exit_initialization();
        if status != OK {
            inst.expect(
                status,
                ERROR,
                &["fmi2ExitInitializationMode", "output F_ext["],
            );
            at_init += 1;
            inst.assert_outputs_finite();
            continue;
        }
        for n in 0..100 {
            let status = inst.step(n as f64 * 1e-3, 1e-3);
            if status != OK {
                inst.expect(
                    status,
                    ERROR,
                    &["fmi2DoStep", "output F_ext[", "is not finite"],
                );
                at_step += 1;
                break;
            }
            inst.assert_outputs_finite();
        }
        inst.assert_outputs_finite();
    }
    assert!(
        at_init > 0 && at_step > 0,
        "{at_init} at init, {at_step} at a step"
    );
}
