//! Drives every exported function of the example FMU in every reachable state of the
//! Co-Simulation state machine (FMI 2.0.4 section 4.2.4) and checks: an allowed call
//! succeeds, a disallowed call returns fmi2Error with a log message. The expected table is
//! the standard's, written in `fmi2_slave::conformance` independently of the crate's own
//! table (the same check runs on the product FMUs). Prints the (function x state) table.

mod common;

use common::first_order::FirstOrder;
use common::vr;
use fmi2_slave::conformance::{self, Hooks, Instance, OK, check_state_table};
use fmi2_slave::state::{Function, State};

/// The example reaches all seven reachable states: StepFailed through |u| > u_max
/// (fmi2Discard), Fatal through its panic hook.
#[test]
fn every_function_in_every_state() {
    let fmu = common::fmu();
    let step_failed = |i: &Instance<FirstOrder>| assert_eq!(i.set("u", 2e3), OK);
    let fatal = |i: &Instance<FirstOrder>| assert_eq!(i.set("label", "panic!"), OK);
    let hooks = Hooks {
        step_failed: Some(&step_failed),
        fatal: Some(&fatal),
    };
    let report = check_state_table(&fmu, &hooks);
    assert_eq!(report.states.len(), 7);
    assert_eq!(report.cells, 7 * (Function::ALL.len() - 2));
    println!("the crate's table:\n{}", fmi2_slave::state::table());
    // The harness picked the example's variables of each type.
    assert!(report.table.contains("fmi2GetReal: `y`, `e[1]`"));
    assert!(report.table.contains("fmi2GetString: `label`"));
    assert_eq!(fmu.vr("label"), vr::LABEL);
}

/// The crate's own table agrees with the standard's, for the reachable states.
#[test]
fn crate_table_matches_standard() {
    const STATES: [State; 7] = common::REACHABLE;
    for &f in Function::ALL {
        if f == Function::Instantiate || f == Function::FreeInstance {
            continue;
        }
        if matches!(f, Function::GetTypesPlatform | Function::GetVersion) {
            continue;
        }
        for s in STATES {
            let standard = conformance::standard_allows(f, s);
            assert_eq!(
                f.supported() && f.allowed().contains(s),
                standard && f.supported(),
                "{} in {}",
                f.name(),
                s.name()
            );
        }
    }
}
