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
