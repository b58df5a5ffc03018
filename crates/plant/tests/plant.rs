//! Behaviour of the simulated cell against closed forms and against its own finer integration.

use panda::{Data, Panda, Vector6, Vector7};
use plant::{Plant, PlantError, PlantInputs, PlantMode, PlantParams};

const H: f64 = 1e-3;

fn free_space() -> PlantParams {
    PlantParams {
        env_offset: -10.0,
        ..PlantParams::default()
    }
}

/// g(q) at the plant's current joints, from an independent model instance.
fn gravity(q: &Vector7) -> Vector7 {
    let model = Panda::gaz2019();
    let mut data = Data::new(&model);
    panda::compute_all_terms(&model, &mut data, q, &Vector7::zeros()).unwrap();
    data.gravity
}

/// Static equilibrium: tau = g(q_init) holds the arm at rest exactly (C q' = tau_f = 0 at
/// q' = 0), the `add_gravity` interface with tau = 0 likewise.
#[test]
fn gravity_compensation_holds_the_arm_still() {
    for add_gravity in [false, true] {
        let mut plant = Plant::new(
            PlantParams {
                add_gravity,
                ..free_space()
            },
            0.0,
        )
        .unwrap();
        let q0 = plant.outputs().q;
        let tau = if add_gravity {
            Vector7::zeros()
        } else {
            gravity(&q0)
        };
        for _ in 0..1000 {
            plant
                .step(
                    H,
                    &PlantInputs {
                        tau,
                        ..Default::default()
                    },
                )
                .unwrap();
        }
        let out = plant.outputs();
        assert!(
            (out.q - q0).amax() < 1e-12,
            "add_gravity={add_gravity}: drift {}",
            (out.q - q0).amax()
        );
        assert!(out.dq.amax() < 1e-12);
        assert_eq!(out.f_ext, Vector6::zeros());
        assert!(!out.contact);
    }
}

/// The `Mx` output (computed when asked) is the diagonal of the dynamically consistent
/// inertia at the state the outputs report, against `panda::cartesian_inertia` (explicit 6x6 inverse) of an
/// independent model instance, along a moving trajectory.
#[test]
fn mx_is_the_dynamically_consistent_inertia_of_the_reported_state() {
    let mut plant = Plant::new(
        PlantParams {
            add_gravity: true,
            ..free_space()
        },
        0.0,
    )
    .unwrap();
    let model = Panda::gaz2019();
    let mut data = Data::new(&model);
    let inputs = PlantInputs {
        tau: Vector7::from_column_slice(&[2.0, -3.0, 1.0, 2.0, 0.5, -0.5, 0.2]),
        ..Default::default()
    };
    for k in 0..300 {
        let out = *plant.outputs();
        panda::compute_all_terms(&model, &mut data, &out.q, &out.dq).unwrap();
        let reference =
            panda::cartesian_inertia(&data, panda::CartesianInertia::DynamicallyConsistent)
                .unwrap()
                .diagonal();
        let mx = plant.cartesian_inertia_diagonal().unwrap();
        let err = ((mx - reference).component_div(&reference)).amax();
        assert!(err < 1e-12, "step {k}: relative error {err}");
        plant.step(H, &inputs).unwrap();
    }
    assert!(plant.outputs().dq.amax() > 0.1, "the arm should move");
}

/// `Mx` is computed when asked, from whatever state the plant is in: after a restored state
/// (the FMU's fmi2SetFMUstate) it equals, bit for bit, the value asked right after the step
/// that reached that state (there from the step's own output evaluation, here from a fresh
/// evaluation of the restored joints), and asking for it changes nothing in the steps that
/// follow (the same trajectory bit for bit as a plant that was never asked).
#[test]
fn mx_on_demand_matches_after_a_restored_state_and_leaves_the_motion_alone() {
    let params = PlantParams {
        add_gravity: true,
        ..free_space()
    };
    let inputs = PlantInputs {
        tau: Vector7::from_column_slice(&[1.0, -2.0, 0.5, 1.5, 0.3, -0.4, 0.1]),
        ..Default::default()
    };
    let (mut asked, mut never) = (
        Plant::new(params.clone(), 0.0).unwrap(),
        Plant::new(params, 0.0).unwrap(),
    );
    let mut saved = None;
    for k in 0..200 {
        asked.step(H, &inputs).unwrap();
        never.step(H, &inputs).unwrap();
        let mx = asked.cartesian_inertia_diagonal().unwrap();
        assert_eq!(asked.outputs(), never.outputs(), "step {k}");
        if k == 99 {
            saved = Some((asked.state().clone(), mx));
        }
    }
    let (state, mx) = saved.unwrap();
    asked.set_state(state.clone());
    assert_eq!(asked.cartesian_inertia_diagonal().unwrap(), mx);
    never.set_state(state);
    for k in 0..50 {
        asked.step(H, &inputs).unwrap();
        never.step(H, &inputs).unwrap();
        assert_eq!(
            asked.outputs(),
            never.outputs(),
            "after the restore, step {k}"
        );
    }
}

/// `add_gravity` adds g(q) of the previous communication point: an external controller that
/// sends tau + g(q) of the state it last measured (one step of delay, g(q_init) at first) to
/// a plant without it gives the same trajectory bit for bit.
#[test]
fn add_gravity_equals_gravity_in_the_command() {
    let mut with = Plant::new(
        PlantParams {
            add_gravity: true,
            ..PlantParams::default()
        },
        0.0,
    )
    .unwrap();
    let mut without = Plant::new(PlantParams::default(), 0.0).unwrap();
    let mut measured = without.outputs().q;
    for k in 0..600 {
        let t = k as f64 * H;
        let amplitude = |j: usize| if j < 4 { 1.0 } else { 0.05 };
        let tau = Vector7::from_fn(|j, _| amplitude(j) * (3.0 * t + j as f64).sin());
        with.step(
            H,
            &PlantInputs {
                tau,
                ..Default::default()
            },
        )
        .unwrap();
        let g = gravity(&measured);
        measured = without.outputs().q;
        without
            .step(
                H,
                &PlantInputs {
                    tau: tau + g,
                    ..Default::default()
                },
            )
            .unwrap();
        assert_eq!(with.outputs(), without.outputs(), "step {k}");
    }
}

/// Unforced, frictionless arm in gravity: total energy is conserved by the dynamics, so its
/// drift measures the integrator; the midpoint rule's drift is second order in the step.
#[test]
fn energy_drift_of_the_free_arm_is_small_and_second_order() {
    let drift = |substeps: i32| {
        let params = PlantParams {
            friction: false,
            substeps,
            ..free_space()
        };
        let mut plant = Plant::new(params, 0.0).unwrap();
        let model = Panda::gaz2019();
        let mut data = Data::new(&model);
        let energy = |q: &Vector7, dq: &Vector7, data: &mut Data| {
            panda::compute_all_terms(&model, data, q, dq).unwrap();
            let kinetic = 0.5 * dq.dot(&(data.mass * dq));
            // Potential energy from the link CoM heights: integrate g along a path would do,
            // but the sum of m_i g z_i is exact; recover it from the model's bodies.
            let mut potential = 0.0;
            for (i, body) in model.bodies().iter().enumerate() {
                let com = data.rotations[i] * body.com + data.positions[i];
                potential += body.mass * 9.81 * com.z;
            }
            kinetic + potential
        };
        let o = plant.outputs();
        let e0 = energy(&o.q, &o.dq, &mut data);
        let mut worst: f64 = 0.0;
        for _ in 0..200 {
            plant.step(H, &PlantInputs::default()).unwrap();
            let o = plant.outputs();
            worst = worst.max((energy(&o.q, &o.dq, &mut data) - e0).abs());
        }
        worst
    };
    let (coarse, fine) = (drift(1), drift(10));
    println!("energy drift over 0.2 s: {coarse:.3e} J (1 step per ms), {fine:.3e} J (10)");
    assert!(
        coarse < 1e-4,
        "energy drift {coarse} J with one step per ms"
    );
    let ratio = coarse / fine;
    assert!(
        (50.0..200.0).contains(&ratio),
        "second order: drift ratio {ratio} for 10x sub-steps"
    );
}

/// A point mass pushed with a constant force onto the surface: free flight in closed form,
/// then the spring; with contact damping it settles where K d = F (Hooke), and `K_env`,
/// `contact`, `penetration` say so.
#[test]
fn point_mass_settles_where_the_spring_balances_the_force() {
    let mut env_k = [0.0; 16];
    env_k[0] = 2000.0;
    let params = PlantParams {
        robot_mode: PlantMode::PointMass,
        mass: 2.0,
        env_offset: -0.01,
        env_d: 60.0,
        env_k,
        ..PlantParams::default()
    };
    let mut plant = Plant::new(params, 0.0).unwrap();
    let push = PlantInputs {
        f_ctrl: Vector6::new(0.0, 0.0, -20.0, 0.0, 0.0, 0.0),
        ..Default::default()
    };
    for k in 1..=50 {
        plant.step(H, &push).unwrap();
        let t = k as f64 * H;
        let free_fall = -0.5 * 10.0 * t * t; // F/m = 10 m/s^2 before contact (t < 44 ms)
        assert!(
            (plant.outputs().x[2] - free_fall).abs() < 10.0 * H * t + 1e-12,
            "t = {t}"
        );
    }
    for _ in 0..3000 {
        plant.step(H, &push).unwrap();
    }
    let out = plant.outputs();
    assert!(
        (out.penetration - 0.01).abs() < 1e-9,
        "penetration {}",
        out.penetration
    );
    assert!((out.f_ext[2] - 20.0).abs() < 1e-6, "force {}", out.f_ext[2]);
    assert!(out.contact);
    assert_eq!(out.k_env[2], 2000.0);
    assert_eq!(
        plant.cartesian_inertia_diagonal().unwrap(),
        Vector6::repeat(2.0)
    );
}

/// `env.K_always`: in free flight (t < 44 ms, above the surface) K_env is 0 by default and
/// the profile's 2000 N/m with the paper's convention (its Fig. 16b); the motion is the
/// same bit for bit (the option only changes what is reported).
#[test]
fn k_env_in_free_space_follows_env_k_always() {
    let mut env_k = [0.0; 16];
    env_k[0] = 2000.0;
    let params = |always: bool| PlantParams {
        robot_mode: PlantMode::PointMass,
        env_offset: -0.01,
        env_k,
        env_k_always: always,
        ..PlantParams::default()
    };
    let (mut ours, mut paper) = (
        Plant::new(params(false), 0.0).unwrap(),
        Plant::new(params(true), 0.0).unwrap(),
    );
    let push = PlantInputs {
        f_ctrl: Vector6::new(0.0, 0.0, -2.0, 0.0, 0.0, 0.0),
        ..Default::default()
    };
    for _ in 0..20 {
        ours.step(H, &push).unwrap();
        paper.step(H, &push).unwrap();
        assert!(!ours.outputs().contact);
        assert_eq!(ours.outputs().k_env[2], 0.0);
        assert_eq!(paper.outputs().k_env[2], 2000.0);
        assert_eq!(ours.outputs().x, paper.outputs().x);
    }
}

/// Bad input: a non-finite torque is rejected by name and leaves the plant as it was; a
/// runaway integration stops with an error instead of producing garbage; bad parameters are
/// named.
#[test]
fn clear_failures() {
    let mut plant = Plant::new(PlantParams::default(), 0.0).unwrap();
    let before = plant.state().clone();
    let mut tau = Vector7::zeros();
    tau[2] = f64::NAN;
    let e = plant
        .step(
            H,
            &PlantInputs {
                tau,
                ..Default::default()
            },
        )
        .unwrap_err();
    assert_eq!(e.to_string(), "input tau[3] = NaN is not finite");
    assert_eq!(plant.state(), &before);

    let mut tau = Vector7::zeros();
    tau[6] = 1e5;
    let e = plant
        .step(
            H,
            &PlantInputs {
                tau,
                ..Default::default()
            },
        )
        .unwrap_err();
    assert!(
        matches!(e, PlantError::Diverged { ref name, .. } if name.starts_with("dq[")),
        "{e}"
    );
    assert_eq!(plant.state(), &before, "a failed step changes nothing");
    assert!(plant.outputs().dq.iter().all(|v| v.is_finite()));

    let mut q_init = panda::READY_POSE;
    q_init[3] = 0.5;
    let e = Plant::new(
        PlantParams {
            q_init,
            ..PlantParams::default()
        },
        0.0,
    )
    .unwrap_err();
    assert!(
        e.to_string().starts_with("q_init[4] = 0.5 is invalid"),
        "{e}"
    );
    let e = Plant::new(
        PlantParams {
            substeps: 0,
            ..PlantParams::default()
        },
        0.0,
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("solver.substeps = 0"), "{e}");
    let e = Plant::new(
        PlantParams {
            mass: -1.0,
            ..PlantParams::default()
        },
        0.0,
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("mass = -1"), "{e}");
    let e = Plant::new(
        PlantParams {
            env_points: 3,
            env_s: [5.0; 16],
            ..PlantParams::default()
        },
        0.0,
    );
    assert!(e.is_ok(), "equal abscissas are a step");
    let mut env_s = [0.0; 16];
    env_s[1] = -1.0;
    let e = Plant::new(
        PlantParams {
            env_points: 2,
            env_s,
            ..PlantParams::default()
        },
        0.0,
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("env.s[2] = -1"), "{e}");
}

/// A serialized plant (the FMU state, in the same binary format as fmi2-slave) continues
/// exactly as the original.
#[test]
fn serde_round_trip_continues_identically() {
    let mut a = Plant::new(
        PlantParams {
            sensor_noise: 0.3,
            sensor_cutoff: 100.0,
            ..PlantParams::default()
        },
        0.0,
    )
    .unwrap();
    let tau = Vector7::from_fn(|j, _| 0.1 * j as f64);
    for _ in 0..50 {
        a.step(
            H,
            &PlantInputs {
                tau,
                ..Default::default()
            },
        )
        .unwrap();
    }
    let bytes = postcard::to_allocvec(&a).unwrap();
    let mut b: Plant = postcard::from_bytes(&bytes).unwrap();
    for _ in 0..50 {
        a.step(
            H,
            &PlantInputs {
                tau,
                ..Default::default()
            },
        )
        .unwrap();
        b.step(
            H,
            &PlantInputs {
                tau,
                ..Default::default()
            },
        )
        .unwrap();
        assert_eq!(a.outputs(), b.outputs());
    }
}

/// No output is ever non-finite, even for parameters in their declared ranges whose forces
/// overflow f64. A sensor noise of 1e308 N: each sample of |N(0, 1)| > 1.8 overflows, so
/// `Plant::new` fails for some seeds (the first sample) and for the others a later step
/// fails, naming the output and leaving the plant as it was. A surface 1e308 m above the TCP
/// (an infinite initial contact force) fails `Plant::new`. (Found by the FMU's conformance
/// probes: before, all of these reported inf or NaN in F_ext with fmi2OK.)
#[test]
fn non_finite_outputs_fail_instead_of_being_reported() {
    let (mut at_new, mut at_step) = (0, 0);
    for seed in 0..10 {
        let noisy = PlantParams {
            sensor_noise: 1e308,
            sensor_seed: seed,
            ..PlantParams::default()
        };
        let mut plant = match Plant::new(noisy, 0.0) {
            Ok(plant) => plant,
            Err(e) => {
                assert!(
                    matches!(e, PlantError::NonFiniteOutput { ref name, .. } if name.starts_with("F_ext[")),
                    "{e}"
                );
                at_new += 1;
                continue;
            }
        };
        for _ in 0..100 {
            let before = plant.state().clone();
            match plant.step(H, &PlantInputs::default()) {
                Ok(out) => assert!(out.f_ext.iter().all(|f| f.is_finite())),
                Err(e) => {
                    assert!(
                        matches!(e, PlantError::NonFiniteOutput { ref name, .. } if name.starts_with("F_ext[")),
                        "{e}"
                    );
                    assert!(e.to_string().contains("is not finite"), "{e}");
                    assert_eq!(plant.state(), &before, "a failed step changes nothing");
                    at_step += 1;
                    break;
                }
            }
        }
    }
    assert!(
        at_new > 0 && at_step > 0,
        "{at_new} at new, {at_step} at a step"
    );

    let e = Plant::new(
        PlantParams {
            env_offset: 1e308,
            ..PlantParams::default()
        },
        0.0,
    )
    .unwrap_err();
    assert!(
        matches!(e, PlantError::NonFiniteOutput { ref name, value, .. } if name == "F_ext[3]" && value.is_infinite()),
        "{e}"
    );
}

/// A diverging step names the joint furthest beyond its velocity bound (relative to it): 1e5
/// N.m on the base or the wrist joint alone blames that joint, although within one step it
/// drags the other joints beyond their bounds too (through M^-1). (Not a law: on joint 4 the
/// coupling makes joint 6 the fastest.)
#[test]
fn divergence_names_the_driven_joint() {
    for j in [0, 6] {
        let mut plant = Plant::new(PlantParams::default(), 0.0).unwrap();
        let mut tau = Vector7::zeros();
        tau[j] = 1e5;
        let e = plant
            .step(
                H,
                &PlantInputs {
                    tau,
                    ..Default::default()
                },
            )
            .unwrap_err();
        assert!(
            matches!(e, PlantError::Diverged { ref name, .. } if *name == format!("dq[{}]", j + 1)),
            "tau[{}] = 1e5: {e}",
            j + 1
        );
    }
}
