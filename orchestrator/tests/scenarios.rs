//! The example scenarios of scenarios/ (on the example FMU) are valid and run.

mod common;

use common::*;
use orchestrator::{batch, plan, run, scenario::Scenario};

fn load(file: &str, dir: &std::path::Path) -> Scenario {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios");
    let text = std::fs::read_to_string(root.join(file)).unwrap();
    let text = text.replace(
        "../target/fmu/FirstOrder.fmu",
        &example_fmu().display().to_string(),
    );
    let path = dir.join(file);
    std::fs::write(&path, text).unwrap();
    Scenario::load(&path).unwrap()
}

#[test]
fn example_scenarios_validate_and_run() {
    let dir = tempdir();
    for file in ["first_order.toml", "sources.toml"] {
        let s = load(file, dir.path());
        let fmus = plan::load_fmus(&s).unwrap();
        let p = plan::build(&s, &fmus, &[]).unwrap_or_else(|e| panic!("{file}: {e:#}"));
        let out = dir.path().join(file.replace(".toml", ""));
        let r = run::execute(&p, run::Mode::Fmi, &out, false).unwrap();
        assert!(r.error.is_none(), "{file}: {:?}", r.error);
    }
    let s = load("first_order_sweep.toml", dir.path());
    let fmus = plan::load_fmus(&s).unwrap();
    let runs = batch::runs(&batch::parameters(&s).unwrap());
    assert_eq!(runs.len(), 16);
    for r in &runs {
        plan::build(&s, &fmus, &r.values).unwrap_or_else(|e| panic!("run {}: {e:#}", r.index));
    }
}
