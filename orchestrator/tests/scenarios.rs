//! The example scenarios of scenarios/ (on the example FMU) are valid and run.

mod common;

use common::*;
use orchestrator::{batch, plan, run, scenario::Scenario};

/// A scenario of scenarios/ with its FMUs read from the example FMU's folder (`--fmu-dir`).
fn load(file: &str) -> Scenario {
    let mut s = Scenario::load(&scenarios_dir().join(file)).unwrap();
    s.fmu_dir = example_fmu().parent().map(Into::into);
    s
}

#[test]
fn example_scenarios_validate_and_run() {
    let dir = tempdir();
    for file in ["first_order.toml", "sources.toml"] {
        let s = load(file);
        let fmus = plan::load_fmus(&s).unwrap();
        let p = plan::build(&s, &fmus, &[], &[]).unwrap_or_else(|e| panic!("{file}: {e:#}"));
        let out = dir.path().join(file.replace(".toml", ""));
        let r = run::execute(&p, run::Mode::Fmi, &out, false).unwrap();
        assert!(r.error.is_none(), "{file}: {:?}", r.error);
    }
    let s = load("first_order_sweep.toml");
    let fmus = plan::load_fmus(&s).unwrap();
    let runs = batch::runs(&batch::parameters(&s).unwrap());
    assert_eq!(runs.len(), 16);
    for r in &runs {
        plan::build(&s, &fmus, &r.values, &[]).unwrap_or_else(|e| panic!("run {}: {e:#}", r.index));
    }
}

/// `--fmu-dir` reads each FMU by its file name from the given folder, and a folder without
/// it is an error naming the path tried.
#[test]
fn fmu_dir_replaces_the_scenarios_fmu_folder() {
    let scenario = scenarios_dir().join("first_order.toml");
    let dir = example_fmu().parent().unwrap().to_path_buf();
    let ok = cosim(&[
        "check",
        scenario.to_str().unwrap(),
        "--fmu-dir",
        dir.to_str().unwrap(),
    ]);
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    let missing = tempdir();
    let bad = cosim(&[
        "check",
        scenario.to_str().unwrap(),
        "--fmu-dir",
        missing.path().to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(!bad.status.success());
    let tried = missing.path().join("FirstOrder.fmu");
    assert!(err.contains(tried.to_str().unwrap()), "{err}");
}
