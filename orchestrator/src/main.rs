//! The `cosim` command line.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};

use orchestrator::batch::{self, Shard, SweepOptions};
use orchestrator::run::{self, Mode};
use orchestrator::{fmu, info, plan, scenario::Scenario};

/// Co-simulate FMI 2.0 Co-Simulation FMUs: fixed step, Jacobi.
#[derive(Parser)]
#[command(name = "cosim", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Load every instance's FMU from this folder, by the file name of its `fmu` path,
    /// instead of from that path relative to the scenario (e.g. FMUs built elsewhere).
    #[arg(long, global = true, value_name = "DIR")]
    fmu_dir: Option<PathBuf>,
}

#[derive(Subcommand)]
enum Command {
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
    /// Run a study file's experiments (batch, all cores) and write the analysis: figures
    /// (SVG), report.md and summary.json (`cargo xtask demo` runs scenarios/study.toml).
    Study {
        /// The study file (TOML).
        study: PathBuf,
        /// Output directory (one folder per experiment, the figures, report.md, summary.json).
        #[arg(long, short)]
        out: PathBuf,
        /// Worker threads (default: the number of cores).
        #[arg(long, short)]
        jobs: Option<usize>,
        /// Apply each experiment's `quick` changes (short horizons, coarse grids).
        #[arg(long)]
        quick: bool,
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

fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

fn mode(native: bool) -> Mode {
    if native { Mode::Native } else { Mode::Fmi }
}

fn load(
    path: &std::path::Path,
    fmu_dir: &Option<PathBuf>,
) -> Result<(Scenario, Vec<std::sync::Arc<fmu::Fmu>>)> {
    let mut s = Scenario::load(path)?;
    s.fmu_dir.clone_from(fmu_dir);
    let fmus = plan::load_fmus(&s)?;
    Ok((s, fmus))
}

fn main_inner() -> Result<()> {
    let cli = Cli::parse();
    orchestrator::register_native_models();
    match cli.command {
        Command::Run {
            scenario,
            out,
            native,
        } => {
            let (s, fmus) = load(&scenario, &cli.fmu_dir)?;
            let p = plan::build(&s, &fmus, &[], &orchestrator::metrics::probes(&fmus))?;
            for w in &p.warnings {
                eprintln!("cosim: warning: {w}");
            }
            let report = run::execute(&p, mode(native), &out, false)?;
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
                m["wall_time"].as_f64().unwrap_or(0.0),
                m["real_time_factor"].as_f64().unwrap_or(0.0),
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
            let (s, fmus) = load(&scenario, &cli.fmu_dir)?;
            let jobs = jobs.unwrap_or_else(cores);
            let opts = SweepOptions {
                jobs,
                shard,
                mode: mode(native),
                reuse: !no_reuse,
                progress: true,
            };
            let rep = batch::sweep(&s, &fmus, &out, &opts)?;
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
        Command::Study {
            study,
            out,
            jobs,
            quick,
        } => {
            let opts = orchestrator::study::StudyOptions {
                fmu_dir: cli.fmu_dir.clone(),
                jobs: jobs.unwrap_or_else(cores),
                quick,
                progress: true,
            };
            orchestrator::study::run(&study, &out, &opts)?;
            eprintln!("cosim: study -> {}", out.join("report.md").display());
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
            let (s, fmus) = load(&scenario, &cli.fmu_dir)?;
            let p = plan::build(&s, &fmus, &[], &orchestrator::metrics::probes(&fmus))?;
            let r = run::bench(&p, &out, repeat)?;
            println!("{}", serde_json::to_string_pretty(&r).expect("json"));
            Ok(())
        }
        Command::Check { scenario } => {
            let (s, fmus) = load(&scenario, &cli.fmu_dir)?;
            let p = plan::build(&s, &fmus, &[], &orchestrator::metrics::probes(&fmus))?;
            for w in &p.warnings {
                eprintln!("cosim: warning: {w}");
            }
            let mut runs = 1;
            if s.sweep.is_some() {
                let params = batch::parameters(&s)?;
                let all = batch::runs(&params);
                for r in &all {
                    plan::build(&s, &fmus, &r.values, &orchestrator::metrics::probes(&fmus))
                        .with_context(|| format!("sweep run {} ({})", r.index, r.name))?;
                }
                runs = all.len();
            }
            println!(
                "{}: ok ({} instances, {} connections, {} source-driven inputs, {} recorded variables, {} steps, {} run(s))",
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

fn main() -> ExitCode {
    match main_inner() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cosim: error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
