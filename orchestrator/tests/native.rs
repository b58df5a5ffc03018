//! Native mode: the example model linked into this test (its source is compiled here, since
//! fmi2-slave ships it as a cdylib example, not a library) gives results equal to the FMI
//! run bit for bit; native mode runs the FMU's own FMI layer (`fmi2_slave::Instance`), so it
//! refuses what the packed product FMUs refuse and follows a tunable parameter set mid-run
//! exactly as they do.

mod common;

#[allow(dead_code)]
#[path = "../../crates/fmi2-slave/examples/first_order.rs"]
mod first_order;

use common::*;
use fmi2_slave::{Causality, Model, Type};
use hybrid_controller::HybridController;
use orchestrator::fmu::Fmu;
use orchestrator::fmu_log;
use orchestrator::hook::NoHook;
use orchestrator::run::{self, Mode};
use orchestrator::slave::{Failure, FmiSlave, Slave};
use orchestrator::{native, plan, scenario::Scenario};
use panda_environment::PandaEnvironment;

const CHAIN: &str = r#"
stop = 3.0
step = 0.001
connections = ["a.y -> b.u", "b.e[1] -> c.u"]

[[instances]]
name = "a"
fmu = "{FMU}"
start = { k = 1.5, T = 0.3, substeps = 4, method = "euler" }

[[instances]]
name = "b"
fmu = "{FMU}"
start = { T = 0.05, y0 = -1.0 }

[[instances]]
name = "c"
fmu = "{FMU}"
start = { active = true }

[[sources]]
type = "minimum_jerk"
position = "a.u"
relative_to = "b.y"
waypoints = [{ t = 0.2, pose = [0.0] }, { t = 1.7, pose = [2.0] }]
"#;

#[test]
fn native_results_equal_fmi_results_bit_for_bit() {
    native::register::<first_order::FirstOrder>();
    let dir = tempdir();
    let path = write_scenario(dir.path(), "chain.toml", CHAIN);
    let s = Scenario::load(&path).unwrap();
    let fmus = plan::load_fmus(&s).unwrap();
    let p = plan::build(&s, &fmus, &[], &[]).unwrap();
    let (fmi, nat) = (dir.path().join("fmi"), dir.path().join("native"));
    let r = run::execute(&p, Mode::Fmi, &fmi, false, &NoHook).unwrap();
    assert!(r.error.is_none(), "{:?}", r.error);
    let r = run::execute(&p, Mode::Native, &nat, false, &NoHook).unwrap();
    assert!(r.error.is_none(), "{:?}", r.error);
    let a = std::fs::read(fmi.join("results.csv")).unwrap();
    let b = std::fs::read(nat.join("results.csv")).unwrap();
    assert_eq!(a.len(), b.len());
    assert!(a == b, "native and FMI results differ");
    let (header, rows) = read_csv(&fmi.join("results.csv"));
    assert_eq!(header, ["time", "a.y", "b.u", "b.e[1]", "c.u", "a.u"]);
    assert_eq!(rows.len(), 3001);
    // relative_to: the setpoint starts at b's initial output y0 = -1 and rises by 2.
    assert_eq!(rows[0][5], -1.0);
    assert!((rows[3000][5] - 1.0).abs() < 1e-15);
    // Re-used instances (fmi2Reset) give the same results as fresh ones, in both modes.
    for mode in [Mode::Fmi, Mode::Native] {
        for k in 0..2 {
            let out = dir.path().join(format!("reuse-{mode:?}-{k}"));
            run::execute(&p, mode, &out, true, &NoHook).unwrap();
            assert!(
                std::fs::read(out.join("results.csv")).unwrap() == a,
                "{mode:?} run {k}"
            );
        }
    }
    run::clear_pool();

    // The benchmark: both modes, identical results, a cost split per instance.
    let b = run::bench(&p, &dir.path().join("bench"), 2, &NoHook).unwrap();
    assert_eq!(b["identical_results"], true);
    assert!(b["fmi_over_native"].as_f64().unwrap() > 0.0);
    assert_eq!(b["fmi"]["do_step"].as_array().unwrap().len(), 3);
    assert!(b["native"]["master"].as_f64().unwrap() > 0.0);
}

/// The value reference of `M`'s variable `name`.
fn vr<M: Model>(name: &str) -> u32 {
    M::variables()
        .vars
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{} has no variable `{name}`", M::MODEL_IDENTIFIER))
        .value_reference
}

/// The value references of `M`'s outputs of type `ty`.
fn outputs<M: Model>(ty: Type) -> Vec<u32> {
    M::variables()
        .vars
        .iter()
        .filter(|v| v.causality == Causality::Output && v.ty() == ty)
        .map(|v| v.value_reference)
        .collect()
}

/// The packed product FMU `<id>.fmu`, imported.
fn product(id: &str) -> Fmu {
    Fmu::load(&product_fmu_dir().join(format!("{id}.fmu"))).unwrap()
}

/// An FMI-mode slave (the C ABI of the packed FMU) and a native one of the same FMU, named
/// `<name>_fmi` and `<name>_native` (their captured logs are told apart by name).
fn both(fmu: &Fmu, name: &str) -> [(String, Box<dyn Slave>); 2] {
    native::register::<HybridController>();
    native::register::<PandaEnvironment>();
    let f = format!("{name}_fmi");
    let n = format!("{name}_native");
    let fmi: Box<dyn Slave> = Box::new(FmiSlave::instantiate(fmu, &f).unwrap());
    let nat = native::instantiate(fmu, &n).unwrap();
    [(f, fmi), (n, nat)]
}

/// One slave of `fmu`: FMI mode or native.
fn slave(fmu: &Fmu, native: bool) -> Box<dyn Slave> {
    native::register::<HybridController>();
    native::register::<PandaEnvironment>();
    let name = &fmu.description.model_identifier;
    if native {
        native::instantiate(fmu, name).unwrap()
    } else {
        Box::new(FmiSlave::instantiate(fmu, name).unwrap())
    }
}

/// Brings a slave to StepComplete at t = 0 (stop time 10 s).
fn initialize(s: &mut dyn Slave) {
    s.setup_experiment(None, 0.0, Some(10.0)).unwrap();
    s.enter_initialization_mode().unwrap();
    s.exit_initialization_mode().unwrap();
}

type Case = (
    &'static str,
    bool,
    fn(&mut dyn Slave) -> Result<(), Failure>,
);

/// Native mode refuses what FMI mode refuses, with the same `Failure` and the same FMU log.
/// The reference is FMI mode: `FmiSlave` over the packed HybridController.fmu through the
/// `fmi` crate (the C ABI whose behaviour the FMU's conformance tests check against the
/// standard's state table). Each case runs on a fresh pair of instances; the messages of
/// both are captured through `fmu_log` (FMI mode: the `fmi` crate's logger callback) and
/// must be equal; then both must also refuse the next step (they are in the Error state).
#[test]
fn native_mode_refuses_what_fmi_mode_refuses_with_the_same_messages() {
    let fmu = product("HybridController");
    let cases: &[Case] = &[
        ("doStep before initialization", false, |s| {
            s.do_step(0.0, 1e-3)
        }),
        ("exit initialization before entering it", false, |s| {
            s.exit_initialization_mode()
        }),
        ("set of an output", true, |s| {
            s.set_real(&[vr::<HybridController>("tau[1]")], &[1.0])
        }),
        ("fixed parameter after initialization", true, |s| {
            s.set_integer(&[vr::<HybridController>("robot.mode")], &[2])
        }),
        ("Boolean that is neither 0 nor 1", true, |s| {
            s.set_boolean(&[vr::<HybridController>("output.gravity")], &[2])
        }),
        ("unknown value reference (set)", true, |s| {
            s.set_real(&[999_999], &[1.0])
        }),
        ("unknown value reference (get)", true, |s| {
            s.get_real(&[vr::<HybridController>("tau[1]"), 999_999], &mut [0.0; 2])
        }),
        ("Real value reference got as an Integer", true, |s| {
            s.get_integer(&[vr::<HybridController>("tau[1]")], &mut [0])
        }),
        ("tunable parameter below its minimum", true, |s| {
            s.set_real(&[vr::<HybridController>("Kd[3]")], &[-1.0])
        }),
        ("NaN input", true, |s| {
            s.set_real(&[vr::<HybridController>("q[1]")], &[f64::NAN])
        }),
        ("communication point off the FMU's time", true, |s| {
            s.do_step(0.5, 1e-3)
        }),
        ("step beyond the stop time", true, |s| s.do_step(0.0, 20.0)),
    ];
    for (what, initialized, call) in cases {
        let mut pair = both(&fmu, "c");
        let mut seen = Vec::new();
        for (name, s) in &mut pair {
            if *initialized {
                initialize(s.as_mut());
            }
            fmu_log::clear();
            let first = call(s.as_mut());
            let first_log = fmu_log::messages(name);
            fmu_log::clear();
            let then = s.do_step(0.0, 1e-3);
            let then_log = fmu_log::messages(name);
            seen.push((first, first_log, then, then_log));
        }
        let (fmi, nat) = (&seen[0], &seen[1]);
        assert_eq!(fmi.0, Err(Failure::Error), "{what}: FMI mode");
        assert!(fmi.1.starts_with("[ERROR] fmi2"), "{what}: {}", fmi.1);
        assert_eq!(fmi.2, Err(Failure::Error), "{what}: FMI mode, next step");
        assert!(
            fmi.3
                .contains("fmi2DoStep: illegal call sequence: not allowed in state Error"),
            "{what}: {}",
            fmi.3
        );
        assert_eq!(nat, fmi, "{what}: native against FMI mode");
    }
    // A GUID mismatch (a model built from other code than the FMU) is refused by
    // fmi2Instantiate in both modes.
    native::register::<PandaEnvironment>();
    let mut other = product("HybridController");
    other.description.model_identifier = "PandaEnvironment".into();
    let e = native::instantiate(&other, "g").err().expect("refused");
    assert!(
        format!("{e:#}").contains("does not match this FMU's GUID"),
        "{e:#}"
    );
}

/// The paper's closed loop (HybridController + PandaEnvironment, Jacobi, h = 1 ms), run at
/// the `Slave` level by one loop in each mode, with the controller's tunable target
/// stiffness `Kd[3]` changed between steps at step 150 (the reason `parameters_changed`
/// exists; the master never does it). Reference: FMI mode, the packed FMUs through the
/// `fmi` crate. Every output of both FMUs (Reals, Integers, Booleans) must have the same
/// bits in native mode at every step. The same run without the change is identical up to
/// step 150 and differs after it, so the change is real and reaches the model in both modes.
#[test]
fn a_tunable_parameter_set_mid_run_gives_bit_identical_fmi_and_native_runs() {
    const STEPS: usize = 400;
    const CHANGE: usize = 150;
    let h = 1e-3;
    let controller = product("HybridController");
    let plant = product("PandaEnvironment");
    type C = HybridController;
    type P = PandaEnvironment;
    let names = |prefix: &str, n: usize| -> Vec<String> {
        (1..=n).map(|i| format!("{prefix}[{i}]")).collect()
    };
    let vrs = |m: fn(&str) -> u32, prefix: &str, n: usize| -> Vec<u32> {
        names(prefix, n).iter().map(|s| m(s)).collect()
    };
    // plant -> controller, and controller -> plant.
    let wires: Vec<(Vec<u32>, Vec<u32>)> = vec![
        (vrs(vr::<P>, "q", 7), vrs(vr::<C>, "q", 7)),
        (vrs(vr::<P>, "dq", 7), vrs(vr::<C>, "dq", 7)),
        (vrs(vr::<P>, "F_ext", 6), vrs(vr::<C>, "F_ext", 6)),
        (vrs(vr::<P>, "K_env", 6), vrs(vr::<C>, "K_env", 6)),
    ];
    let (tau_c, tau_p) = (vrs(vr::<C>, "tau", 7), vrs(vr::<P>, "tau", 7));
    let x_p = vrs(vr::<P>, "x", 6);
    let (x0, dx0, ddx0) = (
        vrs(vr::<C>, "x0", 6),
        vrs(vr::<C>, "dx0", 6),
        vrs(vr::<C>, "ddx0", 6),
    );
    let kd_z = vr::<C>("Kd[3]");
    let outs = |o: fn(Type) -> Vec<u32>| (o(Type::Real), o(Type::Integer), o(Type::Boolean));
    let (outs_c, outs_p) = (outs(outputs::<C>), outs(outputs::<P>));

    // Every output of both FMUs at every communication point, as bits.
    let run = |native: bool, change: bool| -> Vec<Vec<u64>> {
        let (mut c, mut p) = (slave(&controller, native), slave(&plant, native));
        for s in [&mut c, &mut p] {
            s.setup_experiment(None, 0.0, Some(1.0)).unwrap();
            s.enter_initialization_mode().unwrap();
        }
        // The surface 3 cm below the initial TCP; the setpoint goes 8 cm down in 0.3 s.
        p.set_real(&[vr::<P>("env.offset")], &[-0.03]).unwrap();
        c.exit_initialization_mode().unwrap();
        p.exit_initialization_mode().unwrap();
        let mut start = [0.0; 6];
        p.get_real(&x_p, &mut start).unwrap();
        let mut rows = Vec::new();
        let mut buf = vec![0.0; 7];
        for k in 0..STEPS {
            let t = k as f64 * h;
            for (from, to) in &wires {
                let b = &mut buf[..from.len()];
                p.get_real(from, b).unwrap();
                c.set_real(to, b).unwrap();
            }
            c.get_real(&tau_c, &mut buf).unwrap();
            p.set_real(&tau_p, &buf).unwrap();
            // Minimum jerk down by 8 cm over 0.3 s.
            let (d, tt) = (-0.08, 0.3);
            let s = (t / tt).min(1.0);
            let moving = t < tt;
            let pos = d * (10.0 * s.powi(3) - 15.0 * s.powi(4) + 6.0 * s.powi(5));
            let vel = if moving {
                d / tt * (30.0 * s.powi(2) - 60.0 * s.powi(3) + 30.0 * s.powi(4))
            } else {
                0.0
            };
            let acc = if moving {
                d / (tt * tt) * (60.0 * s - 180.0 * s.powi(2) + 120.0 * s.powi(3))
            } else {
                0.0
            };
            let mut pose = start;
            pose[2] += pos;
            c.set_real(&x0, &pose).unwrap();
            c.set_real(&dx0, &[0.0, 0.0, vel, 0.0, 0.0, 0.0]).unwrap();
            c.set_real(&ddx0, &[0.0, 0.0, acc, 0.0, 0.0, 0.0]).unwrap();
            if change && k == CHANGE {
                c.set_real(&[kd_z], &[2000.0]).unwrap();
            }
            let mut row = Vec::new();
            for (s, (real, int, bool)) in [(&mut c, &outs_c), (&mut p, &outs_p)] {
                let mut r = vec![0.0; real.len()];
                s.get_real(real, &mut r).unwrap();
                row.extend(r.iter().map(|x| x.to_bits()));
                let mut n = vec![0; int.len()];
                s.get_integer(int, &mut n).unwrap();
                row.extend(n.iter().map(|&x| x as u64));
                let mut b = vec![0; bool.len()];
                s.get_boolean(bool, &mut b).unwrap();
                row.extend(b.iter().map(|&x| x as u64));
            }
            rows.push(row);
            c.do_step(t, h).unwrap();
            p.do_step(t, h).unwrap();
        }
        rows
    };
    let fmi = run(false, true);
    let native = run(true, true);
    assert_eq!(fmi.len(), STEPS);
    assert!(fmi[0].len() > 100, "{} outputs", fmi[0].len());
    for (k, (a, b)) in fmi.iter().zip(&native).enumerate() {
        if let Some(j) = (0..a.len()).find(|&j| a[j] != b[j]) {
            panic!(
                "step {k}: output {j} differs: FMI {} native {}",
                f64::from_bits(a[j]),
                f64::from_bits(b[j])
            );
        }
    }
    let unchanged = run(true, false);
    assert_eq!(
        unchanged[..=CHANGE],
        native[..=CHANGE],
        "identical until the change"
    );
    let differing = (CHANGE + 1..STEPS)
        .filter(|&k| unchanged[k] != native[k])
        .count();
    assert!(
        differing > (STEPS - CHANGE) * 9 / 10,
        "the change of Kd[3] shows in {differing} of {} steps",
        STEPS - CHANGE - 1
    );
}

/// The paper task (scenarios/paper.toml, first 2 s) with a table source that retunes the
/// controller's tunable stiffness `Kd[3]` from 500 to 2000 N/m at t = 1 s, a run that only
/// works if the FMU's `parameters_changed` takes the new gain: FMI mode (the packed FMUs
/// through the C ABI) and native mode (the same models' `fmi2_slave::Instance`) write
/// byte-identical results, and the retuning is real (the run differs from the untuned one
/// after 1 s, not before).
#[test]
fn a_scenario_retuning_a_parameter_mid_run_is_bit_identical_in_both_modes() {
    native::register::<HybridController>();
    native::register::<PandaEnvironment>();
    let dir = tempdir();
    let paper = std::fs::read_to_string(scenarios_dir().join("paper.toml")).unwrap();
    let base = paper.replacen("stop = 5.0", "stop = 2.0", 1);
    assert_ne!(base, paper, "paper.toml's stop changed: update this test");
    let retuned = format!(
        "{base}\n[[sources]]\ntype = \"table\"\ntarget = \"controller.Kd[3]\"\ninterpolation = \"hold\"\ntime = [0.0, 1.0]\nvalues = [500.0, 2000.0]\n"
    );
    let run = |text: &str, name: &str, mode: Mode| -> Vec<u8> {
        let path = dir.path().join(format!("{name}.toml"));
        std::fs::write(&path, text).unwrap();
        let mut s = Scenario::load(&path).unwrap();
        s.fmu_dir = Some(product_fmu_dir());
        let fmus = plan::load_fmus(&s).unwrap();
        let p = plan::build(&s, &fmus, &[], &[]).unwrap();
        let out = dir.path().join(format!("{name}-{mode:?}"));
        let r = run::execute(&p, mode, &out, false, &NoHook).unwrap();
        assert!(r.error.is_none(), "{name} {mode:?}: {:?}", r.error);
        std::fs::read(out.join("results.csv")).unwrap()
    };
    let fmi = run(&retuned, "retuned", Mode::Fmi);
    let native = run(&retuned, "retuned", Mode::Native);
    assert!(fmi == native, "FMI and native results differ");

    let (header, rows) = read_csv(&dir.path().join("retuned-Fmi").join("results.csv"));
    let kd = header
        .iter()
        .position(|h| h == "controller.Kd[3]")
        .expect("recorded");
    for row in &rows {
        assert_eq!(
            row[kd],
            if row[0] < 1.0 { 500.0 } else { 2000.0 },
            "t = {}",
            row[0]
        );
    }
    let plain = run(&base, "plain", Mode::Native);
    std::fs::write(dir.path().join("plain.csv"), &plain).unwrap();
    let (h0, untuned) = read_csv(&dir.path().join("plain.csv"));
    // Compare the columns both runs record (the retuned run records Kd[3] too).
    let common: Vec<(usize, usize)> = h0
        .iter()
        .enumerate()
        .filter_map(|(i, n)| header.iter().position(|m| m == n).map(|j| (i, j)))
        .collect();
    let differs = |k: usize| common.iter().any(|&(i, j)| untuned[k][i] != rows[k][j]);
    let switch = rows.iter().position(|r| r[0] >= 1.0).unwrap();
    assert!(
        (0..=switch).all(|k| !differs(k)),
        "the runs differ before the retuning"
    );
    let after = (switch + 1..rows.len()).filter(|&k| differs(k)).count();
    assert!(
        after * 10 > (rows.len() - switch - 1) * 9,
        "only {after} rows differ after the retuning"
    );
}
