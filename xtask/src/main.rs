//! `cargo xtask`: the project's automation, in Rust instead of shell scripts.
//!
//! - `cargo xtask test`: the one test command (Rust tests, then the cross-tool tests in `tests/`).
//! - `cargo xtask fmu`: builds and packs the FMUs into `target/fmu/`.
//! - `cargo xtask bench`: the end-to-end speed of the paper task.
//! - `cargo xtask demo`: the paper's study (figures, report.md, summary.json).

mod bench;
mod demo;
mod fmu;
mod python;
mod test;

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, Result, bail};

const USAGE: &str = "usage: cargo xtask <command>

commands:
  demo     the paper's study: builds the FMUs and cosim, runs every experiment of
           scenarios/study.toml and writes results/paper/ (figures, report.md, summary.json)
  test     run every test: `cargo test --workspace`, then the cross-tool Python tests in tests/
           (sets up a pinned virtual environment under target/ on first use)
  bench    the paper task's end-to-end speed: cosim (FMI and native) and the fmpy master,
           measured in one run (target/bench/paper/summary.json)
  fmu      build every FMU in release and write target/fmu/<modelIdentifier>.fmu; fails when a
           checked-in modelDescription.xml differs from the code (`--bless` rewrites them)
";

fn main() {
    if let Err(e) = run() {
        eprintln!("xtask: error: {e:#}");
        std::process::exit(1);
    }
}

fn run() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("test") => test::run(&args[1..]),
        Some("fmu") => fmu::run(&args[1..]),
        Some("bench") => bench::run(&args[1..]),
        Some("demo") => demo::run(&args[1..]),
        Some("-h" | "--help" | "help") | None => {
            print!("{USAGE}");
            Ok(())
        }
        Some(other) => bail!("unknown command `{other}`\n\n{USAGE}"),
    }
}

/// The workspace root (the parent of this crate's folder).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives one level below the workspace root")
        .to_path_buf()
}

/// The cargo target directory (honours `CARGO_TARGET_DIR`).
pub fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(dir) => {
            let dir = PathBuf::from(dir);
            if dir.is_absolute() {
                dir
            } else {
                root().join(dir)
            }
        }
        None => root().join("target"),
    }
}

/// Builds the FMUs (packed into `target/fmu/`) and `cosim` in release; returns cosim's path.
pub fn build_cosim(venv: &python::Venv) -> Result<PathBuf> {
    fmu::build_all(venv, false)?;
    let mut build = cargo();
    build.args(["build", "--release", "-p", "cosim"]);
    fmu::bindgen_env(&mut build, venv);
    run_checked(&mut build).context("building cosim")?;
    Ok(target_dir().join("release/cosim"))
}

/// The `cargo` that runs this xtask.
pub fn cargo() -> Command {
    let mut cmd = Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()));
    cmd.current_dir(root());
    cmd
}

/// Runs `cmd`, failing with its command line when it does not exit with 0.
pub fn run_checked(cmd: &mut Command) -> Result<()> {
    let shown = format!("{cmd:?}");
    let status = cmd
        .status()
        .with_context(|| format!("cannot start {shown}"))?;
    if !status.success() {
        bail!("{shown} failed ({status})");
    }
    Ok(())
}
