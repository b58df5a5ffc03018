//! Test helpers: the example FMU's library (built by `cargo test` as the `first_order`
//! example) and its value references. The raw driver of its C functions (`Lib`) and the
//! recording logger (`Log`) are the reusable ones of `fmi2_slave::conformance`.
#![allow(dead_code)]

use std::path::PathBuf;

#[allow(unused_imports)]
pub use fmi2_slave::conformance::{Lib, Log, Logged};

/// The example's model (its C exports are compiled out under `cfg(test)`).
#[path = "../../examples/first_order.rs"]
pub mod first_order;

/// The example's value references.
pub mod vr {
    pub const U: u32 = 1;
    pub const Y: u32 = 2;
    pub const E1: u32 = 3;
    pub const E2: u32 = 4;
    pub const STEPS: u32 = 5;
    pub const SETTLED: u32 = 6;
    pub const T: u32 = 10;
    pub const K: u32 = 11;
    pub const Y0: u32 = 12;
    pub const U_MAX: u32 = 13;
    pub const SUBSTEPS: u32 = 14;
    pub const ACTIVE: u32 = 15;
    pub const METHOD: u32 = 16;
    pub const LABEL: u32 = 17;
}

/// `target/<profile>/examples/libfirst_order.so`, next to this test's `deps/` folder.
pub fn example_library() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    let profile_dir = exe
        .parent()
        .and_then(|d| d.parent())
        .expect("target/<profile>/deps/<test>");
    let lib = profile_dir.join("examples").join(format!(
        "{}first_order{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    ));
    assert!(
        lib.exists(),
        "{} is missing: it is built by `cargo test -p fmi2-slave` (all targets) or `cargo build -p fmi2-slave --example first_order`",
        lib.display()
    );
    lib
}

/// Packs the example into a fresh folder and returns the .fmu path.
pub fn example_fmu(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fmi2-slave-test-{}-{tag}", std::process::id()));
    let (path, _) =
        fmi2_slave::pack::write_fmu(&example_library(), &dir).expect("packing the example");
    path
}

/// The example's library, loaded through the conformance driver.
pub fn lib() -> Lib {
    Lib::load(&example_library()).expect("load the example")
}

/// The example as an `Fmu` of the conformance harness (its model type is the example's
/// source, compiled into this test too).
pub fn fmu() -> fmi2_slave::conformance::Fmu<first_order::FirstOrder> {
    fmi2_slave::conformance::Fmu::load(&example_library())
}

/// FirstOrder's scenario of the conformance checks: parameters of instance k, the input u at
/// step n, `steps` steps of 2 ms.
pub fn scenario(steps: usize) -> fmi2_slave::conformance::Scenario<'static> {
    use fmi2_slave::conformance::Scalar;
    fn parameters(k: usize) -> Vec<(&'static str, Scalar)> {
        vec![
            ("T", Scalar::Real(0.1 + 0.01 * k as f64)),
            ("k", Scalar::Real(1.0 + 0.1 * k as f64)),
            ("substeps", Scalar::Integer(1 + (k % 3) as i32)),
        ]
    }
    fn inputs(k: usize, n: usize) -> Vec<(&'static str, f64)> {
        vec![("u", (n as f64 * 0.01 + k as f64).cos())]
    }
    fmi2_slave::conformance::Scenario {
        step: 0.002,
        steps,
        parameters: &parameters,
        inputs: &inputs,
    }
}

/// The states a call sequence can reach (all but StepInProgress and StepCanceled: the
/// layer's steps are synchronous).
pub const REACHABLE: [fmi2_slave::State; 7] = [
    fmi2_slave::State::Instantiated,
    fmi2_slave::State::InitializationMode,
    fmi2_slave::State::StepComplete,
    fmi2_slave::State::StepFailed,
    fmi2_slave::State::Terminated,
    fmi2_slave::State::Error,
    fmi2_slave::State::Fatal,
];
