//! The example FMU through the `fmi` crate (0.8), the importer of the orchestrator:
//! instantiate, initialize, step, get/set of every type, FMU state round trips, a model
//! panic as fmi2Fatal, and 64 instances stepped concurrently in 8 threads.

mod common;

use std::ffi::CString;
use std::sync::OnceLock;

use common::vr;
use fmi::fmi2::Fmi2Error;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::{FmiImport, FmiStatus};

fn import() -> &'static Fmi2Import {
    static IMPORT: OnceLock<Fmi2Import> = OnceLock::new();
    IMPORT.get_or_init(|| {
        let fmu = common::example_fmu("fmi-crate");
        let import = fmi::import::from_path(&fmu).expect("import the example FMU");
        // The importer extracted the archive into its own temporary folder.
        std::fs::remove_dir_all(fmu.parent().unwrap()).unwrap();
        import
    })
}

fn initialized(name: &str, setup: impl FnOnce(&mut InstanceCS)) -> InstanceCS {
    let mut inst = import()
        .instantiate_cs(name, false, true)
        .expect("instantiate");
    Common::setup_experiment(&mut inst, None, 0.0, None).unwrap();
    setup(&mut inst);
    Common::enter_initialization_mode(&mut inst).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    inst
}

fn real(inst: &mut InstanceCS, r: u32) -> f64 {
    let mut v = [0.0];
    inst.get_real(&[r], &mut v).unwrap();
    v[0]
}

/// y(t) of T y' + y = k u from y(0) = y0 with constant u.
fn closed_form(t: f64, t_const: f64, k: f64, u: f64, y0: f64) -> f64 {
    k * u + (y0 - k * u) * (-t / t_const).exp()
}

#[test]
fn model_description_is_read() {
    let md = import().model_description();
    assert_eq!(md.model_name, "FirstOrder");
    assert_eq!(md.fmi_version, "2.0");
    let cs = md.co_simulation.as_ref().expect("CoSimulation");
    assert_eq!(cs.model_identifier, "FirstOrder");
}

#[test]
fn step_matches_closed_form() {
    let mut inst = initialized("closed-form", |i| {
        i.set_real(&[vr::T, vr::K, vr::Y0], &[0.5, 3.0, 1.0])
            .unwrap();
    });
    inst.set_real(&[vr::U], &[2.0]).unwrap();
    let h = 0.01;
    for n in 0..200 {
        inst.do_step(n as f64 * h, h, true).unwrap();
        let t = (n + 1) as f64 * h;
        let y = real(&mut inst, vr::Y);
        assert!(
            (y - closed_form(t, 0.5, 3.0, 2.0, 1.0)).abs() < 1e-12,
            "t = {t}: y = {y}"
        );
    }
    assert_eq!(inst.last_successful_time().unwrap(), 2.0);
    assert!(!inst.terminated().unwrap());
    Common::terminate(&mut inst).unwrap();
}

#[test]
fn get_and_set_every_type() {
    let mut inst = initialized("types", |i| {
        i.set_integer(&[vr::METHOD], &[2]).unwrap(); // Enumeration: euler
    });
    // Real
    inst.set_real(&[vr::U, vr::K], &[1.5, -2.0]).unwrap();
    assert_eq!(real(&mut inst, vr::K), -2.0);
    // Integer and Enumeration
    inst.set_integer(&[vr::SUBSTEPS], &[4]).unwrap();
    let mut ints = [0; 3];
    inst.get_integer(&[vr::SUBSTEPS, vr::METHOD, vr::STEPS], &mut ints)
        .unwrap();
    assert_eq!(ints, [4, 2, 0]);
    // Boolean
    let mut b = [0];
    inst.get_boolean(&[vr::ACTIVE], &mut b).unwrap();
    assert_eq!(b, [1]);
    inst.set_boolean(&[vr::ACTIVE], &[0]).unwrap();
    inst.get_boolean(&[vr::ACTIVE], &mut b).unwrap();
    assert_eq!(b, [0]);
    // String
    inst.set_string(&[vr::LABEL], &[CString::new("hello # world").unwrap()])
        .unwrap();
    let mut s = [CString::default()];
    inst.get_string(&[vr::LABEL], &mut s).unwrap();
    assert_eq!(s[0].to_str().unwrap(), "hello # world");
    // A step with active = false holds y; the Integer output counts it.
    inst.do_step(0.0, 0.1, true).unwrap();
    assert_eq!(real(&mut inst, vr::Y), 0.0);
    inst.get_integer(&[vr::STEPS], &mut ints[..1]).unwrap();
    assert_eq!(ints[0], 1);
    // Out of range and type mismatches are errors.
    assert!(matches!(
        inst.set_real(&[vr::K], &[1e9]),
        Err(Fmi2Error::Error)
    ));
}

#[test]
fn fixed_parameters_are_rejected_after_initialization() {
    let mut inst = initialized("fixed", |_| {});
    assert!(matches!(
        inst.set_real(&[vr::Y0], &[1.0]),
        Err(Fmi2Error::Error)
    ));
}

#[test]
fn fmu_state_round_trip() {
    let mut inst = initialized("state", |i| {
        i.set_real(&[vr::T], &[0.3]).unwrap();
    });
    inst.set_real(&[vr::U], &[1.0]).unwrap();
    let h = 0.05;
    for n in 0..10 {
        inst.do_step(n as f64 * h, h, true).unwrap();
    }
    let saved = inst.get_fmu_state().unwrap();
    let run = |inst: &mut InstanceCS| -> Vec<f64> {
        (10..30)
            .map(|n| {
                inst.set_real(&[vr::U], &[(n as f64 * 0.7).sin()]).unwrap();
                inst.do_step(n as f64 * h, h, true).unwrap();
                let mut v = [0.0; 3];
                inst.get_real(&[vr::Y, vr::E1, vr::E2], &mut v).unwrap();
                v[0] + 10.0 * v[1] + 100.0 * v[2]
            })
            .collect()
    };
    let first = run(&mut inst);
    assert!(inst.set_fmu_state(&saved).ok().is_ok());
    let second = run(&mut inst);
    assert_eq!(
        first, second,
        "re-stepping from a restored state must repeat the outputs exactly"
    );

    // Serialized: into a second, fresh instance.
    let bytes = inst.serialize_fmu_state(&saved).unwrap();
    assert_eq!(&bytes[..8], b"FMI2SLVS");
    let mut other = import().instantiate_cs("state-copy", false, true).unwrap();
    let restored = other.deserialize_fmu_state(&bytes).unwrap();
    assert!(other.set_fmu_state(&restored).ok().is_ok());
    let third = run(&mut other);
    assert_eq!(
        first, third,
        "a deserialized state must repeat the outputs exactly"
    );

    // Corrupted bytes are rejected.
    let mut bad = bytes.clone();
    bad[9] ^= 0xff;
    assert!(matches!(
        other.deserialize_fmu_state(&bad),
        Err(Fmi2Error::Error)
    ));
}

#[test]
fn model_panic_is_fatal_not_abort() {
    let mut inst = initialized("panic", |i| {
        i.set_string(&[vr::LABEL], &[CString::new("panic!").unwrap()])
            .unwrap();
    });
    assert!(matches!(
        inst.do_step(0.0, 0.1, true),
        Err(Fmi2Error::Fatal)
    ));
    // Everything afterwards is refused, without crashing.
    assert!(matches!(
        inst.do_step(0.0, 0.1, true),
        Err(Fmi2Error::Error)
    ));
    let mut v = [0.0];
    assert!(matches!(
        inst.get_real(&[vr::Y], &mut v),
        Err(Fmi2Error::Error)
    ));
    // Other instances are unaffected.
    let ok = initialized("after-panic", |_| {});
    ok.do_step(0.0, 0.1, true).unwrap();
}

/// Outputs of one instance with its own parameters over 500 steps.
fn trajectory(i: usize) -> Vec<f64> {
    let t_const = 0.1 + 0.01 * i as f64;
    let k = 1.0 + 0.1 * i as f64;
    let mut inst = initialized(&format!("par-{i}"), |inst| {
        inst.set_real(&[vr::T, vr::K], &[t_const, k]).unwrap();
        inst.set_integer(&[vr::SUBSTEPS], &[1 + (i % 3) as i32])
            .unwrap();
    });
    let h = 0.002;
    (0..500)
        .map(|n| {
            inst.set_real(&[vr::U], &[(n as f64 * 0.01 + i as f64).cos()])
                .unwrap();
            inst.do_step(n as f64 * h, h, true).unwrap();
            real(&mut inst, vr::Y)
        })
        .collect()
}

#[test]
fn many_instances_in_threads_match_sequential() {
    let sequential: Vec<Vec<f64>> = (0..64).map(trajectory).collect();
    let parallel: Vec<Vec<f64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..8)
            .map(|t| {
                s.spawn(move || {
                    (0..8)
                        .map(|j| (t * 8 + j, trajectory(t * 8 + j)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        let mut all: Vec<(usize, Vec<f64>)> = handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect();
        all.sort_by_key(|(i, _)| *i);
        all.into_iter().map(|(_, v)| v).collect()
    });
    assert_eq!(sequential, parallel);
}
