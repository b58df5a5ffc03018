//! `cosim`, the product's command line: the generic master's commands
//! (`orchestrator::cli`) with the paper's study plugged in: its metrics of switching and
//! force in every run and sweep (`study::metrics::SwitchMetrics`), `cosim study`, and the
//! product FMUs' models linked for `--native`.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod allocator;
mod compat;
use orchestrator::cli::{self, Global};
use orchestrator::native;
use study::metrics::SwitchMetrics;

/// Co-simulate FMI 2.0 Co-Simulation FMUs: fixed step, Jacobi.
#[derive(Parser)]
#[command(name = "cosim", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    #[command(flatten)]
    global: Global,
}

#[derive(Subcommand)]
enum Command {
    #[command(flatten)]
    Master(cli::Command),
    /// Run a study file's experiments (batch, all cores) and write the analysis: figures
    /// (SVG), report.md and summary.json (`cargo xtask demo` runs scenarios/study.toml).
    Study {
        /// The study file (TOML).
        study: PathBuf,
        /// Output directory (one folder per experiment, the figures, report.md, summary.json).
        #[arg(long, short)]
        out: PathBuf,
        /// Worker threads (default: the number of cores).
        #[arg(long, short, value_parser = cli::parse_jobs)]
        jobs: Option<usize>,
        /// Apply each experiment's `quick` changes (short horizons, coarse grids).
        #[arg(long)]
        quick: bool,
    },
    /// Write the FMI Cross-Check kit of each product FMU (the .fmu, `_in.csv` recorded from
    /// the scenario's closed loop, `_ref.csv` of the FMU alone, `_ref.opt`, README.md) into
    /// DIR/fmus/2.0/cs/linux64/hybrid-fmi/VERSION/MODEL/, and the runs they come from into
    /// DIR/runs/.
    Compat {
        /// Output directory.
        #[arg(long, short)]
        out: PathBuf,
        /// The closed loop the inputs are recorded from.
        #[arg(long, default_value = "scenarios/paper.toml")]
        scenario: PathBuf,
        /// The window's stop time (s); the CSVs must stay within the rules' 1 MB.
        #[arg(long, default_value_t = compat::STOP)]
        stop: f64,
    },
}

fn main() -> ExitCode {
    allocator::configure_for_batches();
    let args = Cli::parse();
    native::register::<hybrid_controller::HybridController>();
    native::register::<panda_environment::PandaEnvironment>();
    cli::exit(match args.command {
        Command::Master(command) => cli::execute(command, &args.global, &SwitchMetrics),
        Command::Study {
            study,
            out,
            jobs,
            quick,
        } => {
            let opts = study::StudyOptions {
                fmu_dir: args.global.fmu_dir.clone(),
                jobs: jobs.unwrap_or_else(cli::cores),
                quick,
                progress: true,
            };
            study::run(&study, &out, &opts).map(|_| {
                eprintln!("cosim: study -> {}", out.join("report.md").display());
            })
        }
        Command::Compat {
            out,
            scenario,
            stop,
        } => compat::run(&scenario, &out, stop, &args.global),
    })
}
