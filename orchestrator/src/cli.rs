//! The master's command line: `run`, `sweep`, `merge`, `export`, `info`, `check`, `bench`, `verify`,
//! as clap definitions that a binary embeds (`#[command(flatten)]`) next to its own
//! subcommands, and their execution with the binary's [`Hook`].

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};

use crate::batch::{self, RunList, Shard, Subset, SweepOptions};
use crate::check::Verdict;
use crate::clock::MasterClock;
use crate::fmu::{self, Fmu};
use crate::hook::Hook;
use crate::run::{self, Limits, Mode};
use crate::scenario::{AlgorithmKind, Scenario};
use crate::{independence, info, plan, slurm, ssp};

/// Options of every subcommand.
#[derive(Args, Clone, Debug, Default)]
pub struct Global {
    /// Load every instance's FMU from this folder, by the file name of its `fmu` path,
    /// instead of from that path relative to the scenario (e.g. FMUs built elsewhere).
    #[arg(long, global = true, value_name = "DIR")]
    pub fmu_dir: Option<PathBuf>,
    /// A step other than an FMU's preferred one (its DefaultExperiment stepSize) is an
    /// error instead of a warning.
    #[arg(long, global = true)]
    pub strict: bool,
    /// The co-simulation algorithm, instead of the scenario's `algorithm` (default jacobi).
    #[arg(long, global = true, value_enum)]
    pub algorithm: Option<AlgorithmKind>,
    /// Gauss-Seidel: the instances in stepping order, comma-separated, instead of the
    /// scenario's `order` (default: derived from the connections).
    #[arg(long, global = true, value_delimiter = ',', value_name = "INSTANCES")]
    pub order: Option<Vec<String>>,
    /// How the master computes its communication points: `product` t_k = start + k step
    /// (default), or `sum` t_(k+1) = t_k + step, as masters that accumulate time do (to
    /// check that results do not depend on it).
    #[arg(long, global = true, value_enum, default_value_t)]
    pub clock: MasterClock,
    /// An SSP scenario (.ssp, .ssd): the parameter set to apply where its bindings carry
    /// several (without it, `run` refuses such an SSP and `sweep` runs every set).
    #[arg(long, global = true, value_name = "NAME")]
    pub parameter_set: Option<String>,
}

/// The ceilings of `run`, `sweep` and `check` ([`Limits`]): sizes in bytes, with an optional
/// binary suffix (`K`, `M`, `G`, `T`: 10G = 10 GiB).
#[derive(Args, Clone, Debug)]
pub struct LimitArgs {
    /// Refuse a run or sweep that could write more than this (estimated before it starts:
    /// rows x values x 25 bytes, plus run.json and metrics.json, for every run).
    #[arg(long, value_name = "BYTES", value_parser = parse_size, default_value = "10G")]
    pub max_output_bytes: u64,
    /// Refuse a run that could keep more than this in memory (the values probed for the
    /// metrics, 8 bytes per row each); a sweep runs fewer runs at once to stay below it.
    #[arg(long, value_name = "BYTES", value_parser = parse_size, default_value = "4G")]
    pub max_memory_bytes: u64,
    /// Refuse a sweep of more runs than this (the product of its list lengths).
    #[arg(long, value_name = "N", default_value_t = run::DEFAULT_MAX_RUNS)]
    pub max_runs: u64,
}

impl LimitArgs {
    pub fn limits(&self) -> Limits {
        Limits {
            max_output_bytes: self.max_output_bytes,
            max_memory_bytes: self.max_memory_bytes,
            max_runs: self.max_runs,
        }
    }
}

/// What each run of a sweep writes ([`run::Output`]): `--traces`, `--run-files`.
#[derive(Args, Clone, Copy, Debug, Default)]
pub struct OutputArgs {
    /// Per-run results: `csv` writes runs/*/results.csv, `arrow` runs/*/results.arrow (an
    /// Apache Arrow IPC file of the same columns and values), `none` writes none (the
    /// summary and metrics.json, computed from the probes in memory, are the same).
    #[arg(long, value_enum, default_value = "csv")]
    pub traces: run::Traces,
    /// Per-run files: `all` writes runs/*/run.json and metrics.json, `none` writes neither
    /// (summary.csv and sweep.json are the same, and `cosim merge` needs only them).
    #[arg(long, value_enum, default_value = "all")]
    pub run_files: run::RunFiles,
}

impl OutputArgs {
    pub fn output(&self) -> run::Output {
        run::Output {
            traces: self.traces,
            run_files: self.run_files,
        }
    }
}

/// `123`, `64K`, `10G` (binary multiples; `B`, `iB` accepted: `10GiB`), checked.
pub fn parse_size(s: &str) -> Result<u64, String> {
    let t = s.trim();
    let t = t
        .strip_suffix("iB")
        .or_else(|| t.strip_suffix('B'))
        .unwrap_or(t);
    let (digits, shift) = match t.char_indices().last() {
        Some((i, c)) if c.is_ascii_alphabetic() => {
            let shift = match c.to_ascii_uppercase() {
                'K' => 10,
                'M' => 20,
                'G' => 30,
                'T' => 40,
                'P' => 50,
                _ => return Err(format!("`{s}`: unknown size suffix `{c}` (K, M, G, T, P)")),
            };
            (&t[..i], shift)
        }
        _ => (t, 0),
    };
    let n: u64 = digits
        .trim()
        .parse()
        .map_err(|_| format!("`{s}`: expected a number of bytes, e.g. 500M or 10G"))?;
    n.checked_mul(1u64 << shift)
        .ok_or_else(|| format!("`{s}` does not fit in 64 bits"))
}

/// `--jobs`: 1 to [`batch::MAX_JOBS`].
pub fn parse_jobs(s: &str) -> Result<usize, String> {
    let n: usize = s
        .trim()
        .parse()
        .map_err(|_| format!("`{s}`: expected a number of worker threads"))?;
    if n == 0 || n > batch::MAX_JOBS {
        return Err(format!(
            "{n} worker threads: --jobs takes 1 to {}",
            batch::MAX_JOBS
        ));
    }
    Ok(n)
}

/// The master's subcommands.
#[derive(Subcommand, Clone, Debug)]
pub enum Command {
    /// Run a scenario: writes results.csv (or the scenario's `output`), run.json and
    /// metrics.json into --out.
    Run {
        /// The scenario file (TOML), or an SSP 1.0 system (.ssp, .ssd, a folder with SystemStructure.ssd).
        scenario: PathBuf,
        /// Output directory (created).
        #[arg(long, short)]
        out: PathBuf,
        /// Link the models natively instead of going through the FMI C ABI.
        #[arg(long)]
        native: bool,
        /// The results file: `csv` (results.csv, or the scenario's `output`), `arrow` (an
        /// Apache Arrow IPC file of the same columns and values: results.arrow, or `output`
        /// with the extension .arrow), `none` (metrics.json only).
        #[arg(long, value_enum, default_value = "csv")]
        traces: run::Traces,
        #[command(flatten)]
        limits: LimitArgs,
    },
    /// Run the scenario's [sweep] (the Cartesian product of its parameter lists) in parallel.
    Sweep {
        /// The scenario file (TOML) with a [sweep] table, or an SSP whose bindings carry several parameter sets.
        scenario: PathBuf,
        /// Output directory: runs/<index>-<name>/, summary.csv, sweep.json.
        #[arg(long, short)]
        out: PathBuf,
        /// Worker threads, 1 to 256 (default: the number of cores); never more than the runs.
        #[arg(long, short, value_parser = parse_jobs)]
        jobs: Option<usize>,
        /// Run only the runs i with i % N == K - 1 (K from 1 to N), e.g. for a Slurm job array.
        #[arg(long, value_name = "K/N", conflicts_with = "runs")]
        shard: Option<Shard>,
        /// Run only these runs: indices and ranges from 0, e.g. `3,7-9` (what
        /// `cosim merge --missing` prints).
        #[arg(long, value_name = "LIST")]
        runs: Option<RunList>,
        /// Link the models natively instead of going through the FMI C ABI.
        #[arg(long)]
        native: bool,
        /// Instantiate afresh for every run instead of re-using instances with fmi2Reset.
        #[arg(long)]
        no_reuse: bool,
        #[command(flatten)]
        output: OutputArgs,
        #[command(flatten)]
        limits: LimitArgs,
    },
    /// Join the summary.csv of shard directories into one, equal to an unsharded sweep's.
    Merge {
        /// Shard output directories.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Where the merged summary.csv goes.
        #[arg(long, short, required_unless_present = "missing")]
        out: Option<PathBuf>,
        /// Print the runs the directories lack, as a `--runs` list (nothing when none), and
        /// merge nothing; a directory without summary.csv (a shard that did not finish)
        /// counts as having no runs.
        #[arg(long, conflicts_with = "out")]
        missing: bool,
    },
    /// Write a sweep as a Slurm job array (one shard per task) and a merge job that runs when
    /// every task succeeded; with --submit, submit both and print their job ids.
    Slurm {
        /// The scenario file (TOML) with a [sweep] table, or an SSP whose bindings carry several parameter sets.
        scenario: PathBuf,
        /// Array tasks (shards), 1 to 1000.
        #[arg(long)]
        shards: usize,
        /// Folder of the scripts (sweep.sbatch, merge.sbatch), the shards' outputs
        /// (shard-K/), the merged summary (merged/) and the logs (logs/).
        #[arg(long, short)]
        out: PathBuf,
        /// CPUs of each task (its --jobs).
        #[arg(long, default_value_t = 1)]
        cpus_per_task: usize,
        /// Time limit of each job.
        #[arg(long, default_value = "01:00:00")]
        time: String,
        /// Submit the array, then the merge with --dependency=afterok.
        #[arg(long)]
        submit: bool,
        /// What each shard's runs write (passed on to `cosim sweep`).
        #[command(flatten)]
        output: OutputArgs,
    },
    /// Write the scenario as an SSP 1.0 archive (SystemStructure.ssd, its FMUs, one .ssv
    /// parameter set per component and run; sources as setpoint FMU components) for other
    /// system simulators. The archive is the only file written.
    Export {
        /// The scenario file (TOML).
        scenario: PathBuf,
        /// The archive to write (replaced atomically when it exists; not a directory).
        #[arg(long, value_name = "OUT.ssp")]
        ssp: PathBuf,
        /// The setpoint FMU that the scenario's [[sources]] become (default: Setpoint.fmu in
        /// --fmu-dir, or next to the first instance's FMU).
        #[arg(long, value_name = "FMU")]
        setpoint_fmu: Option<PathBuf>,
        /// Refuse a sweep of more runs (parameter sets) than this.
        #[arg(long, value_name = "N", default_value_t = crate::ssp::export::DEFAULT_MAX_RUNS)]
        max_runs: u64,
    },
    /// Show an FMU's variables (causality, variability, type, unit, start), capabilities and
    /// default experiment.
    Info {
        /// The .fmu file.
        fmu: PathBuf,
    },
    /// Validate a scenario (and every run of its sweep) without running it, within the limits
    /// of `run` and `sweep`; prints the estimated output size.
    Check {
        /// The scenario file (TOML), or an SSP 1.0 system (.ssp, .ssd, a folder with SystemStructure.ssd).
        scenario: PathBuf,
        /// Also run it with Jacobi, Jacobi with a sequential exchange, Gauss-Seidel and
        /// Jacobi with `--clock sum`, and report whether every recorded value is identical
        /// (the clock run: within 1e-10 of each column's scale); fails when one is not.
        #[arg(long, requires = "out")]
        independence: bool,
        /// With --independence: where the four runs go (jacobi/, sequential-exchange/,
        /// gauss-seidel/, jacobi-clock-sum/, independence.json).
        #[arg(long, short)]
        out: Option<PathBuf>,
        /// What a sweep's runs would write (as `cosim sweep` takes it): the estimate counts
        /// only that.
        #[command(flatten)]
        output: OutputArgs,
        #[command(flatten)]
        limits: LimitArgs,
    },
    /// Time a scenario: FMI mode and (when its models are linked) native mode, alternating;
    /// prints medians, the cost split (each instance's steps vs. the master) and the
    /// FMI/native ratio, and writes bench.json.
    Bench {
        /// The scenario file (TOML), or an SSP 1.0 system (.ssp, .ssd, a folder with SystemStructure.ssd).
        scenario: PathBuf,
        /// Output directory (fmi/, native/, bench.json).
        #[arg(long, short)]
        out: PathBuf,
        /// Repetitions per mode.
        #[arg(long, default_value_t = 5)]
        repeat: usize,
    },
    /// Check a result CSV (another tool's, or a cosim results.csv with --instance) against
    /// a reference CSV (e.g. a cross-check kit's `_ref.csv`) by the FMI Cross-Check's band
    /// rule (fmpy's): per variable pass or FAIL and the worst sample; exits non-zero when a
    /// variable fails.
    Verify {
        /// The result to check (CSV, cross-check format: time first, quoted names).
        result: PathBuf,
        /// The reference (CSV, same format); every one of its variables must be in the result.
        #[arg(long = "ref", value_name = "REF.csv")]
        reference: PathBuf,
        /// Compare the result's columns `INSTANCE.name` with the reference's `name`.
        #[arg(long)]
        instance: Option<String>,
        /// The window checked (default: the reference's first and last time); both or none.
        #[arg(long, requires = "stop")]
        start: Option<f64>,
        #[arg(long, requires = "start")]
        stop: Option<f64>,
        /// The share of a variable's samples allowed outside the band (fmpy: 0.1).
        #[arg(long, default_value_t = 0.1)]
        max_outside: f64,
        /// Refuse a CSV larger than this.
        #[arg(long, value_name = "BYTES", value_parser = parse_size, default_value = "256M")]
        max_bytes: u64,
    },
}

/// The number of cores (the default of `--jobs`).
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

fn mode(native: bool) -> Mode {
    if native { Mode::Native } else { Mode::Fmi }
}

/// Loads a scenario (with `--fmu-dir`) and its FMUs: one configuration of an SSP.
pub fn load(path: &Path, global: &Global) -> Result<(Scenario, Vec<Arc<Fmu>>)> {
    load_sets(path, global, ssp::import::Sets::One)
}

/// [`load`], with every parameter set of an SSP (.ssp, .ssd, or a folder with its
/// SystemStructure.ssd) a run of a sweep when `sets` says so.
pub fn load_sets(
    path: &Path,
    global: &Global,
    sets: ssp::import::Sets,
) -> Result<(Scenario, Vec<Arc<Fmu>>)> {
    let (mut s, fmus) = if ssp::import::is_ssp(path) {
        let opts = ssp::import::Options {
            parameter_set: global.parameter_set.clone(),
            fmu_dir: global.fmu_dir.clone(),
            sets,
        };
        ssp::import::load(path, &opts)?
    } else {
        let mut s = Scenario::load(path)?;
        s.fmu_dir.clone_from(&global.fmu_dir);
        let fmus = plan::load_fmus(&s)?;
        (s, fmus)
    };
    s.strict = global.strict;
    if let Some(a) = global.algorithm {
        s.algorithm = a;
    }
    if let Some(o) = &global.order {
        s.order = Some((o.clone(), "--order".into()));
    }
    s.clock = global.clock;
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
            traces,
            limits,
        } => {
            let (s, fmus) = load(&scenario, global)?;
            let p = plan::build(&s, &fmus, &[], &hook.probes(&s, &fmus))?;
            warn(&p);
            run::check_metric_keys::<H>(&p)?;
            let output = run::Output {
                traces,
                ..Default::default()
            };
            limits.limits().check_run(&run::estimate_for(&p, output)?)?;
            let file = traces.file_name(&p.output);
            let mut own: Vec<&str> = file.iter().map(String::as_str).collect();
            own.extend(plan::RUN_FILES);
            run::guard_scenario(&s, &out, &own)?;
            let report = run::execute_output(&p, mode(native), &out, false, output, hook)?;
            let shown = file
                .as_ref()
                .map_or(out.join("metrics.json"), |f| out.join(f));
            if let Some(e) = report.error {
                return Err(e.context(format!(
                    "the run stopped; the rows up to the failure are in {}",
                    shown.display()
                )));
            }
            let m = &report.metrics;
            if let Some(e) = &m.ended {
                eprintln!(
                    "cosim: instance `{}` ended the simulation at t = {} (fmi2Terminated): {} rows up to t = {} in {}",
                    e.instance,
                    e.at,
                    m.rows,
                    e.at,
                    shown.display()
                );
            }
            eprintln!(
                "cosim: {} steps in {:.3} s ({:.0}x real time) -> {}",
                p.steps,
                m.wall_time,
                m.real_time_factor.unwrap_or(0.0),
                out.display()
            );
            verdicts(&m.checks)
        }
        Command::Sweep {
            scenario,
            out,
            jobs,
            shard,
            runs,
            native,
            no_reuse,
            output,
            limits,
        } => {
            let (s, fmus) = load_sets(&scenario, global, ssp::import::Sets::Every)?;
            let subset = match (shard, runs) {
                (Some(k), _) => Subset::Shard(k),
                (None, Some(r)) => Subset::Runs(r),
                (None, None) => Subset::All,
            };
            let opts = SweepOptions {
                jobs: jobs.unwrap_or_else(cores),
                subset,
                mode: mode(native),
                traces: output.traces,
                run_files: output.run_files,
                reuse: !no_reuse,
                progress: true,
            };
            let rep = batch::sweep_limited(&s, &fmus, &out, &opts, &limits.limits(), hook)?;
            for (k, (check, _)) in s.checks.iter().enumerate() {
                let failed = |m: &Option<run::RunMetrics<H::Metrics>>| {
                    m.as_ref()
                        .is_some_and(|m| m.checks.get(k).is_some_and(|v| !v.passed))
                };
                let failing = rep.metrics.iter().filter(|(_, m)| failed(m)).count();
                eprintln!(
                    "cosim: check `{}` failed in {failing} of {} runs (column check.{} of summary.csv)",
                    check.name, rep.runs, check.name
                );
            }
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
        Command::Merge { dirs, out, missing } => {
            let Some(out) = out.filter(|_| !missing) else {
                if let Some(list) = batch::missing(&dirs)? {
                    println!("{list}");
                    eprintln!("cosim: {} run(s) missing", list.count());
                }
                return Ok(());
            };
            let n = batch::merge(&dirs, &out)?;
            eprintln!(
                "cosim: merged {n} runs -> {}",
                out.join("summary.csv").display()
            );
            Ok(())
        }
        Command::Slurm {
            scenario,
            shards,
            out,
            cpus_per_task,
            time,
            submit,
            output,
        } => {
            let (s, fmus) = load_sets(&scenario, global, ssp::import::Sets::Every)?;
            if s.sweep.is_none() {
                bail!(
                    "{}: no [sweep]: a single run needs no job array",
                    scenario.display()
                );
            }
            let output = output.output();
            batch::validate_for(&s, &fmus, &Subset::All, output, &Limits::default(), hook)?;
            let absolute = |p: &Path| {
                std::path::absolute(p).with_context(|| format!("cannot resolve {}", p.display()))
            };
            let job = slurm::Job {
                cosim: std::env::current_exe().context("cannot find the cosim executable")?,
                scenario: absolute(&scenario)?,
                fmu_dir: global.fmu_dir.as_deref().map(absolute).transpose()?,
                shards,
                cpus_per_task,
                time,
                out: absolute(&out)?,
                output,
            };
            let (array, merge) = job.write()?;
            eprintln!("cosim: wrote {} and {}", array.display(), merge.display());
            if submit {
                let (a, m) = slurm::submit(&array, &merge)?;
                println!("{a} {m}");
                eprintln!(
                    "cosim: submitted the array as job {a} and the merge as job {m} (afterok:{a})"
                );
            }
            Ok(())
        }
        Command::Export {
            scenario,
            ssp,
            setpoint_fmu,
            max_runs,
        } => {
            let (s, fmus) = load(&scenario, global)?;
            let options = crate::ssp::export::Options {
                setpoint_fmu,
                max_runs,
            };
            let e = crate::ssp::export::export(&s, &fmus, &options, &ssp)?;
            eprintln!(
                "cosim: {} components, {} parameter set(s), {} entries -> {}",
                e.components,
                e.sets,
                e.entries.len(),
                ssp.display()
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
            Limits::default().check_run(&run::estimate(&p)?)?;
            let r = run::bench(&p, &out, repeat, hook)?;
            println!("{}", serde_json::to_string_pretty(&r).expect("json"));
            Ok(())
        }
        Command::Verify {
            result,
            reference,
            instance,
            start,
            stop,
            max_outside,
            max_bytes,
        } => {
            let rule = crate::verify::BandRule {
                max_outside,
                ..Default::default()
            };
            let window = start.zip(stop);
            let report = crate::verify::verify_files(
                &result,
                &reference,
                instance.as_deref(),
                window,
                &rule,
                max_bytes,
            )?;
            println!("{report}");
            if !report.passed() {
                bail!(
                    "{} does not pass against {}: {}",
                    result.display(),
                    reference.display(),
                    report.failures().join(", ")
                );
            }
            Ok(())
        }
        Command::Check {
            scenario,
            independence,
            out,
            output,
            limits,
        } => {
            let limits = limits.limits();
            let (s, fmus) = load_sets(&scenario, global, ssp::import::Sets::Every)?;
            let p = plan::build(&s, &fmus, &[], &hook.probes(&s, &fmus))?;
            warn(&p);
            let e = run::estimate_for(&p, output.output())?;
            let (runs, output_bytes) = if s.sweep.is_some() {
                let c =
                    batch::validate_for(&s, &fmus, &Subset::All, output.output(), &limits, hook)?;
                (c.total, c.output_bytes)
            } else {
                run::check_metric_keys::<H>(&p)?;
                limits.check_run(&e)?;
                (1, e.output_bytes())
            };
            println!(
                "{}: ok ({} instances, {} connections, {} source-driven variables, {} recorded variables, {} checks, {} steps, {} run(s))",
                scenario.display(),
                p.instances.len(),
                p.links.len(),
                p.sources.iter().map(|s| s.targets.len()).sum::<usize>(),
                p.columns.len(),
                p.checks.len(),
                p.steps,
                runs
            );
            println!(
                "estimated output: at most {} ({} run(s) of {} rows x {} values; --max-output-bytes = {})",
                run::show_bytes(output_bytes),
                runs,
                e.rows,
                e.width,
                run::show_bytes(limits.max_output_bytes)
            );
            match out.filter(|_| independence) {
                Some(out) => independent(&s, &fmus, &out, &limits, hook),
                None => Ok(()),
            }
        }
    }
}

/// `check --independence`: the four runs within `limits`, the report on stdout and in
/// independence.json; fails when the results depend on the algorithm.
fn independent<H: Hook>(
    s: &Scenario,
    fmus: &[Arc<Fmu>],
    out: &Path,
    limits: &Limits,
    hook: &H,
) -> Result<()> {
    let p = plan::build(s, fmus, &[], &hook.probes(s, fmus))?;
    let e = run::estimate(&p)?;
    let four = Limits {
        max_output_bytes: limits.max_output_bytes / 4,
        ..*limits
    };
    four.check_run(&e)
        .context("--independence writes four runs")?;
    run::guard_scenario(s, out, &["independence.json"])?;
    let r = independence::check(s, fmus, out, hook)?;
    print!("{}", independence::describe(&r));
    std::fs::write(
        out.join("independence.json"),
        serde_json::to_string_pretty(&r).expect("json") + "\n",
    )
    .with_context(|| format!("cannot write {}", out.join("independence.json").display()))?;
    if !r.independent() {
        bail!(
            "the results depend on the master algorithm (see {})",
            out.join("independence.json").display()
        );
    }
    Ok(())
}

/// Prints every check's verdict; fails naming the checks that failed.
fn verdicts(checks: &[Verdict]) -> Result<()> {
    for v in checks {
        let word = if v.passed { "pass" } else { "FAIL" };
        eprintln!("cosim: check `{}`: {word}: {}", v.name, v.detail);
    }
    let failed: Vec<String> = checks
        .iter()
        .filter(|v| !v.passed)
        .map(|v| format!("`{}`", v.name))
        .collect();
    if !failed.is_empty() {
        bail!(
            "{} of {} checks failed: {}",
            failed.len(),
            checks.len(),
            failed.join(", ")
        );
    }
    Ok(())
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
