//! Native mode: the example model linked into this test (its source is compiled here, since
//! fmi2-slave ships it as a cdylib example, not a library) gives results equal to the FMI
//! run bit for bit.

mod common;

#[allow(dead_code)]
#[path = "../../crates/fmi2-slave/examples/first_order.rs"]
mod first_order;

use common::*;
use orchestrator::run::{self, Mode};
use orchestrator::{native, plan, scenario::Scenario};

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
    let r = run::execute(&p, Mode::Fmi, &fmi, false).unwrap();
    assert!(r.error.is_none(), "{:?}", r.error);
    let r = run::execute(&p, Mode::Native, &nat, false).unwrap();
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
            run::execute(&p, mode, &out, true).unwrap();
            assert!(
                std::fs::read(out.join("results.csv")).unwrap() == a,
                "{mode:?} run {k}"
            );
        }
    }
    run::clear_pool();

    // The benchmark: both modes, identical results, a cost split per instance.
    let b = run::bench(&p, &dir.path().join("bench"), 2).unwrap();
    assert_eq!(b["identical_results"], true);
    assert!(b["fmi_over_native"].as_f64().unwrap() > 0.0);
    assert_eq!(b["fmi"]["do_step"].as_array().unwrap().len(), 3);
    assert!(b["native"]["master"].as_f64().unwrap() > 0.0);
}

#[test]
fn native_mode_without_a_linked_model_is_a_clear_error() {
    let dir = tempdir();
    let path = write_scenario(dir.path(), "chain.toml", CHAIN);
    let o = cosim(&[
        "run",
        path.to_str().unwrap(),
        "--out",
        dir.path().join("o").to_str().unwrap(),
        "--native",
    ]);
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("no native model for modelIdentifier `FirstOrder`"),
        "{e}"
    );
}
