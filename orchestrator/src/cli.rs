//! The master's command line: `run`, `sweep`, `merge`, `info`, `check`, `bench`, as clap
//! definitions that a binary embeds (`#[command(flatten)]`) next to its own subcommands, and
//! their execution with the binary's [`Hook`].

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};

use crate::batch::{self, Shard, SweepOptions};
use crate::fmu::{self, Fmu};
use crate::hook::Hook;
use crate::run::{self, Mode};
use crate::scenario::Scenario;
use crate::{info, plan};

/// Options of every subcommand.
#[derive(Args, Clone, Debug, Default)]
pub struct Global {
    /// Load every instance's FMU from this folder, by the file name of its `fmu` path,
    /// instead of from that path relative to the scenario (e.g. FMUs built elsewhere).
    #[arg(long, global = true, value_name = "DIR")]
    pub fmu_dir: Option<PathBuf>,
}

/// The master's subcommands.
#[derive(Subcommand, Clone, Debug)]
pub enum Command {
    /// Run a scenario: writes results.csv (or the scenario's `output`), run.json and
    /// metrics.json into --out.
    Run {
        /// The scenario file (TOML).
        scenario: PathBuf,
        /// Output directory (created).
        #[arg(long, short)]
        out: PathBuf,
        /// Link the models natively instead of going through the FMI C ABI.
        #[arg(long)]
        native: bool,
    },
    /// Run the scenario's [sweep] (the Cartesian product of its parameter lists) in parallel.
    Sweep {
        /// The scenario file (TOML) with a [sweep] table.
        scenario: PathBuf,
        /// Output directory: runs/<index>-<name>/, summary.csv, sweep.json.
        #[arg(long, short)]
        out: PathBuf,
        /// Worker threads (default: the number of cores).
        #[arg(long, short)]
        jobs: Option<usize>,
        /// Run only the runs i with i % N == K - 1 (K from 1 to N), e.g. for a Slurm job array.
        #[arg(long, value_name = "K/N")]
        shard: Option<Shard>,
        /// Link the models natively instead of going through the FMI C ABI.
        #[arg(long)]
        native: bool,
        /// Instantiate afresh for every run instead of re-using instances with fmi2Reset.
        #[arg(long)]
        no_reuse: bool,
    },
    /// Join the summary.csv of shard directories into one, equal to an unsharded sweep's.
    Merge {
        /// Shard output directories.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Where the merged summary.csv goes.
        #[arg(long, short)]
        out: PathBuf,
    },
    /// Show an FMU's variables (causality, variability, type, unit, start), capabilities and
    /// default experiment.
    Info {
        /// The .fmu file.
        fmu: PathBuf,
    },
    /// Validate a scenario (and every run of its sweep) without running it.
    Check {
        /// The scenario file (TOML).
        scenario: PathBuf,
    },
    /// Time a scenario: FMI mode and (when its models are linked) native mode, alternating;
    /// prints medians, the cost split (each instance's steps vs. the master) and the
    /// FMI/native ratio, and writes bench.json.
    Bench {
        /// The scenario file (TOML).
        scenario: PathBuf,
        /// Output directory (fmi/, native/, bench.json).
        #[arg(long, short)]
        out: PathBuf,
        /// Repetitions per mode.
        #[arg(long, default_value_t = 5)]
        repeat: usize,
    },
}

/// The number of cores (the default of `--jobs`).
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

fn mode(native: bool) -> Mode {
    if native { Mode::Native } else { Mode::Fmi }
}

/// Loads a scenario (with `--fmu-dir`) and its FMUs.
pub fn load(path: &Path, global: &Global) -> Result<(Scenario, Vec<Arc<Fmu>>)> {
    let mut s = Scenario::load(path)?;
    s.fmu_dir.clone_from(&global.fmu_dir);
    let fmus = plan::load_fmus(&s)?;
    Ok((s, fmus))
}

fn warn(p: &plan::Plan) {
    for w in &p.warnings {
        eprintln!("cosim: warning: {w}");
    }
}

/// Runs one of the master's subcommands with `hook`'s probes and metrics.
pub fn execute<H: Hook>(command: Command, global: &Global, hook: &H) -> Result<()> {
    match command {
        Command::Run {
            scenario,
            out,
            native,
        } => {
            let (s, fmus) = load(&scenario, global)?;
            let p = plan::build(&s, &fmus, &[], &hook.probes(&s, &fmus))?;
            warn(&p);
            let report = run::execute(&p, mode(native), &out, false, hook)?;
            if let Some(e) = report.error {
                return Err(e.context(format!(
                    "the run stopped; the rows up to the failure are in {}",
                    out.join(&p.output).display()
                )));
            }
            let m = &report.metrics;
            eprintln!(
                "cosim: {} steps in {:.3} s ({:.0}x real time) -> {}",
                p.steps,
                m.wall_time,
                m.real_time_factor.unwrap_or(0.0),
                out.display()
            );
            Ok(())
        }
        Command::Sweep {
            scenario,
            out,
            jobs,
            shard,
            native,
            no_reuse,
        } => {
            let (s, fmus) = load(&scenario, global)?;
            let opts = SweepOptions {
                jobs: jobs.unwrap_or_else(cores),
                shard,
                mode: mode(native),
                reuse: !no_reuse,
                progress: true,
            };
            let rep = batch::sweep(&s, &fmus, &out, &opts, hook)?;
            if !rep.failed.is_empty() {
                for (i, e) in &rep.failed {
                    eprintln!("cosim: run {i} failed: {e}");
                }
                bail!(
                    "{} of {} runs failed (see {})",
                    rep.failed.len(),
                    rep.runs,
                    out.join("summary.csv").display()
                );
            }
            eprintln!(
                "cosim: {} runs -> {}",
                rep.runs,
                out.join("summary.csv").display()
            );
            Ok(())
        }
        Command::Merge { dirs, out } => {
            let n = batch::merge(&dirs, &out)?;
            eprintln!(
                "cosim: merged {n} runs -> {}",
                out.join("summary.csv").display()
            );
            Ok(())
        }
        Command::Info { fmu } => {
            let f = fmu::Fmu::load(&fmu)?;
            print!("{}", info::describe(&f));
            Ok(())
        }
        Command::Bench {
            scenario,
            out,
            repeat,
        } => {
            let (s, fmus) = load(&scenario, global)?;
            let p = plan::build(&s, &fmus, &[], &hook.probes(&s, &fmus))?;
            let r = run::bench(&p, &out, repeat, hook)?;
            println!("{}", serde_json::to_string_pretty(&r).expect("json"));
            Ok(())
        }
        Command::Check { scenario } => {
            let (s, fmus) = load(&scenario, global)?;
            let probes = hook.probes(&s, &fmus);
            let p = plan::build(&s, &fmus, &[], &probes)?;
            warn(&p);
            let mut runs = 1;
            if s.sweep.is_some() {
                let params = batch::parameters(&s)?;
                let all = batch::runs(&params);
                for r in &all {
                    plan::build(&s, &fmus, &r.values, &probes)
                        .with_context(|| format!("sweep run {} ({})", r.index, r.name))?;
                }
                runs = all.len();
            }
            println!(
                "{}: ok ({} instances, {} connections, {} source-driven variables, {} recorded variables, {} steps, {} run(s))",
                scenario.display(),
                p.instances.len(),
                p.links.len(),
                p.sources.iter().map(|s| s.targets.len()).sum::<usize>(),
                p.columns.len(),
                p.steps,
                runs
            );
            Ok(())
        }
    }
}

/// The exit code of a command's result, printing the error chain (`cosim: error: ...`).
pub fn exit(result: Result<()>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cosim: error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
