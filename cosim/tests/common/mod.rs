//! Test helpers of the `cosim` binary's tests: the master's (the example FMU, scenario
//! fixtures, corrupt copies, the product FMUs' folder) and the binary itself.
#![allow(dead_code)]

#[path = "../../../orchestrator/tests/common/mod.rs"]
mod master;

pub use master::*;

/// Runs the built `cosim` binary.
pub fn cosim(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(args)
        .output()
        .expect("running cosim")
}
