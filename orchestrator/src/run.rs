//! One run: instantiate the slaves, write run.json, co-simulate into results.csv, write
//! metrics.json ([`RunMetrics`]: the master's timings and counts, and the hook's metrics). A
//! run that stops on an FMU failure keeps the rows written so far.

use std::cell::RefCell;
use std::collections::{BTreeMap, HashMap};
use std::path::Path;
use std::time::Instant;

use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value as Json, json};

use crate::check::{self, Verdict};
use crate::hook::{Hook, Probes};
use crate::master::{self, Ended, Profiling};
use crate::plan::Plan;
use crate::recorder::{self, Recorder};
use crate::scenario::Scenario;
use crate::slave::Slave;

/// How the slaves are driven.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mode {
    /// Through the FMI 2.0 C ABI (the `fmi` crate).
    Fmi,
    /// The Rust models linked into `cosim`, through their variable tables.
    Native,
}

/// What a run writes of its recorded variables (`cosim sweep --traces`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, clap::ValueEnum)]
pub enum Traces {
    /// results.csv ([`crate::recorder`]), as `cosim run` writes it.
    #[default]
    Csv,
    /// results.arrow, an Apache Arrow IPC file of the same columns and values
    /// ([`crate::columnar`]; the scenario's `output` with the extension `.arrow`).
    Arrow,
    /// No results file: only run.json and metrics.json, whose hook metrics and checks come
    /// from the probes kept in memory (the same values as with `csv`).
    None,
}

/// What a run writes besides its traces (`cosim sweep --run-files`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, clap::ValueEnum)]
pub enum RunFiles {
    /// run.json and metrics.json in the run's folder.
    #[default]
    All,
    /// Neither: the run's metrics reach only its caller (a sweep's summary.csv); with
    /// `--traces none` the run's folder is not even created.
    None,
}

/// Everything a run writes into its folder: its traces and its run files.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Output {
    pub traces: Traces,
    pub run_files: RunFiles,
}

impl Traces {
    /// The file the traces go to, for the scenario's `output` (e.g. results.csv): that name,
    /// the name with the extension `.arrow`, or none.
    pub fn file_name(&self, output: &str) -> Option<String> {
        match self {
            Traces::Csv => Some(output.to_string()),
            Traces::Arrow => Some(
                Path::new(output)
                    .with_extension("arrow")
                    .to_string_lossy()
                    .into_owned(),
            ),
            Traces::None => None,
        }
    }
}

impl Output {
    /// Whether the run writes anything (so needs its folder).
    pub fn writes_files(&self) -> bool {
        self.traces != Traces::None || self.run_files != RunFiles::None
    }
}

/// The ceilings a run or a sweep is checked against before it starts (`cosim run`, `sweep`
/// and `check`: `--max-output-bytes`, `--max-memory-bytes`, `--max-runs`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// The most bytes the run (or the sweep, all its runs) may write, by [`Estimate`].
    pub max_output_bytes: u64,
    /// The most bytes a run may keep in memory (the probes' values of every step and the
    /// results buffer; times the worker threads for a sweep).
    pub max_memory_bytes: u64,
    /// The most runs a sweep may have (the product of its list lengths).
    pub max_runs: u64,
}

/// 10 GiB.
pub const DEFAULT_MAX_OUTPUT_BYTES: u64 = 10 << 30;
/// 4 GiB.
pub const DEFAULT_MAX_MEMORY_BYTES: u64 = 4 << 30;
pub const DEFAULT_MAX_RUNS: u64 = 1_000_000;

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            max_output_bytes: DEFAULT_MAX_OUTPUT_BYTES,
            max_memory_bytes: DEFAULT_MAX_MEMORY_BYTES,
            max_runs: DEFAULT_MAX_RUNS,
        }
    }
}

/// A size for messages: `12.5 GiB (13421772800 bytes)`.
pub fn show_bytes(bytes: u64) -> String {
    let units = ["bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"];
    let mut x = bytes as f64;
    let mut u = 0;
    while x >= 1024.0 && u + 1 < units.len() {
        x /= 1024.0;
        u += 1;
    }
    if u == 0 {
        format!("{bytes} bytes")
    } else {
        format!("{x:.1} {} ({bytes} bytes)", units[u])
    }
}

/// An upper bound of what one run writes and keeps in memory, computed before it starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Estimate {
    /// Rows of results.csv (steps + 1) and values per row (time included).
    pub rows: u64,
    pub width: u64,
    /// results.csv: the header and rows x width x [`recorder::MAX_CELL_BYTES`]; results.arrow:
    /// [`crate::columnar::max_bytes`]; 0 when the run writes no traces.
    pub results_bytes: u64,
    /// run.json (its exact size) and metrics.json ([`METRICS_JSON_ALLOWANCE`]); 0 when the run
    /// writes no run files.
    pub files_bytes: u64,
    /// Probed values per row, kept in memory for the hook's metrics.
    pub probes: u64,
    /// The probes' values of every row (8 bytes each) and the results buffer (one row when
    /// the run writes no traces; twice the buffer for Arrow, which transposes it into
    /// columns).
    pub memory_bytes: u64,
}

/// What metrics.json is counted for in an [`Estimate`] (the hook's metrics are not known
/// before the run).
pub const METRICS_JSON_ALLOWANCE: u64 = 64 << 10;

impl Estimate {
    /// Every byte the run writes.
    pub fn output_bytes(&self) -> u64 {
        self.results_bytes.saturating_add(self.files_bytes)
    }
}

fn overflow(what: &str) -> anyhow::Error {
    anyhow::anyhow!("{what} does not fit in 64 bits; the run is far too large")
}

/// The [`Estimate`] of `plan` writing results.csv, run.json and metrics.json (checked
/// arithmetic: an error, never a wrap, when it overflows).
pub fn estimate(plan: &Plan) -> Result<Estimate> {
    estimate_for(plan, Output::default())
}

/// The [`Estimate`] of `plan` writing `output`: only what is written is counted.
pub fn estimate_for(plan: &Plan, output: Output) -> Result<Estimate> {
    let rows = plan
        .steps
        .checked_add(1)
        .ok_or_else(|| overflow("steps + 1"))?;
    let names: Vec<String> = plan.columns.iter().map(|c| c.name.clone()).collect();
    let width = names.len() as u64 + 1;
    let buffer = rows
        .checked_mul(width)
        .map_or(recorder::MAX_PENDING_VALUES, |n| {
            n.min(recorder::MAX_PENDING_VALUES)
        });
    let (results_bytes, buffer_values) = match output.traces {
        Traces::Csv => (recorder::max_bytes(&names, rows), Some(buffer)),
        Traces::Arrow => (
            crate::columnar::max_bytes(&names, rows, recorder::batch_rows(width)),
            buffer.checked_mul(2),
        ),
        Traces::None => (Some(0), Some(width)),
    };
    let results_bytes = results_bytes.ok_or_else(|| overflow("the size of the results"))?;
    let buffer_values = buffer_values.ok_or_else(|| overflow("the results buffer"))?;
    let files_bytes = match output.run_files {
        RunFiles::All => {
            let run_json = serde_json::to_string_pretty(&run_json(plan)).expect("plans serialize");
            run_json.len() as u64 + 1 + METRICS_JSON_ALLOWANCE
        }
        RunFiles::None => 0,
    };
    let memory_bytes = (plan.probes.len() as u64)
        .checked_mul(rows)
        .and_then(|n| n.checked_mul(8))
        .and_then(|n| n.checked_add(buffer_values.checked_mul(8)?))
        .ok_or_else(|| overflow("the memory of the probes"))?;
    Ok(Estimate {
        rows,
        width,
        results_bytes,
        files_bytes,
        probes: plan.probes.len() as u64,
        memory_bytes,
    })
}

impl Limits {
    /// Refuses a run whose [`Estimate`] exceeds the output or memory ceiling, with the
    /// numbers and the flag that raises it.
    pub fn check_run(&self, e: &Estimate) -> Result<()> {
        if e.output_bytes() > self.max_output_bytes {
            anyhow::bail!(
                "the run would write up to {} ({} rows x {} values x at most {} bytes, plus \
                 run.json and metrics.json), more than --max-output-bytes = {}; shorten it \
                 (`stop`, `step`, `record`) or raise --max-output-bytes",
                show_bytes(e.output_bytes()),
                e.rows,
                e.width,
                recorder::MAX_CELL_BYTES,
                show_bytes(self.max_output_bytes)
            );
        }
        if e.memory_bytes > self.max_memory_bytes {
            anyhow::bail!(
                "the run would keep up to {} in memory (the probes of the layer above: {} values \
                 of 8 bytes per row, {} rows), more than --max-memory-bytes = {}; shorten it \
                 or raise --max-memory-bytes",
                show_bytes(e.memory_bytes),
                e.probes,
                e.rows,
                show_bytes(self.max_memory_bytes)
            );
        }
        Ok(())
    }
}

/// Refuses to write any of `names` into `out` when that file is the scenario's own file (the
/// file the user named or the base it extends), e.g. `--out .` next to the scenario.
pub fn guard_scenario(scenario: &Scenario, out: &Path, names: &[&str]) -> Result<()> {
    let own: Vec<std::path::PathBuf> = [&scenario.origin, &scenario.path]
        .into_iter()
        .filter_map(|p| std::fs::canonicalize(p).ok())
        .collect();
    for name in names {
        let target = out.join(name);
        if let Ok(t) = std::fs::canonicalize(&target)
            && own.contains(&t)
        {
            anyhow::bail!(
                "{} is the scenario file itself; the run would overwrite it (choose another --out)",
                target.display()
            );
        }
    }
    Ok(())
}

/// run.json: the fully resolved run.
pub fn run_json(plan: &Plan) -> Json {
    let instances: Vec<Json> = plan
        .instances
        .iter()
        .map(|i| {
            let starts: Map<String, Json> = i
                .starts
                .iter()
                .map(|s| (s.name.clone(), crate::plan::to_json(&s.value)))
                .collect();
            json!({
                "name": i.name,
                "fmu": i.fmu.path.display().to_string(),
                "guid": i.fmu.description.guid,
                "start_values": starts,
            })
        })
        .collect();
    let connections: Vec<Json> = plan
        .links
        .iter()
        .map(|l| json!([l.from_name, l.to_name]))
        .collect();
    let sources: Vec<&String> = plan.sources.iter().flat_map(|s| &s.target_names).collect();
    json!({
        "start": plan.start,
        "stop": plan.stop,
        "step": plan.step,
        "instances": instances,
        "connections": connections,
        "sources": sources,
    })
}

/// metrics.json of a run. Timings (s): `wall_time` (instantiation to metrics, everything),
/// `loop_time` (the stepping loop: exchange, sources, recording into memory, the FMUs'
/// steps), `write_time` (formatting and writing results.csv or results.arrow, after the loop);
/// `real_time_factor` = (stop - start) / loop_time (the co-simulation's),
/// `wall_real_time_factor` = (stop - start) / wall_time (the whole run's), `steps_per_second`
/// = steps / loop_time; each `null` when not finite.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct RunMetrics<M> {
    /// The run reached `stop`.
    pub completed: bool,
    /// The run ended early, normally, because an FMU asked it to (fmi2Terminated).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ended: Option<Ended>,
    pub steps: u64,
    /// Rows written to the results.
    pub rows: u64,
    pub wall_time: f64,
    pub loop_time: f64,
    pub write_time: f64,
    pub real_time_factor: Option<f64>,
    pub wall_real_time_factor: Option<f64>,
    pub steps_per_second: Option<f64>,
    /// With profiling (`cosim bench`): the seconds in each instance's steps, and the rest of
    /// the loop (exchange, sources, recording).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile: Option<Profile>,
    /// Why the run stopped early.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// The verdicts of the scenario's checks, in its order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub checks: Vec<Verdict>,
    /// The hook's metrics.
    #[serde(flatten)]
    pub metrics: M,
}

/// Where a profiled run's loop time went: the seconds in each instance's fmi2DoStep, with
/// [`Profiling::Exchange`] in each instance's fmi2Get*/fmi2Set* calls of the exchange, and the
/// rest of the loop (`master`: the exchange's copies, sources, recording; with
/// [`Profiling::Steps`] also the fmi2Get*/fmi2Set* calls).
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Profile {
    pub do_step: BTreeMap<String, f64>,
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub exchange: BTreeMap<String, f64>,
    pub master: f64,
}

fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

fn write_json(path: &Path, value: &impl Serialize) -> Result<()> {
    let text = serde_json::to_string_pretty(value).expect("metrics and plans serialize");
    std::fs::write(path, text + "\n").with_context(|| format!("cannot write {}", path.display()))
}

type Key = (usize, String, Mode);

thread_local! {
    /// Instances kept by this thread between batch runs (re-used after fmi2Reset).
    static POOL: RefCell<HashMap<Key, Box<dyn Slave>>> = RefCell::new(HashMap::new());
}

/// Drops this thread's kept instances.
pub fn clear_pool() {
    POOL.with(|p| p.borrow_mut().clear());
}

fn key(plan: &Plan, i: usize, mode: Mode) -> Key {
    (
        std::sync::Arc::as_ptr(&plan.instances[i].fmu) as usize,
        plan.instances[i].name.clone(),
        mode,
    )
}

/// Creates the slaves of `plan`; with `reuse`, takes instances kept by this thread and resets
/// them (fmi2Reset) instead of instantiating anew.
pub fn instantiate(plan: &Plan, mode: Mode, reuse: bool) -> Result<Vec<Box<dyn Slave>>> {
    let mut slaves = Vec::new();
    for (i, inst) in plan.instances.iter().enumerate() {
        if reuse {
            let kept = POOL.with(|p| p.borrow_mut().remove(&key(plan, i, mode)));
            if let Some(mut s) = kept
                && s.reset().is_ok()
            {
                slaves.push(s);
                continue;
            }
        }
        let s: Box<dyn Slave> = match mode {
            Mode::Fmi => crate::slave3::instantiate(&inst.fmu, &inst.name)?,
            Mode::Native => crate::native::instantiate(&inst.fmu, &inst.name)?,
        };
        slaves.push(s);
    }
    Ok(slaves)
}

fn keep(plan: &Plan, mode: Mode, slaves: Vec<Box<dyn Slave>>) {
    POOL.with(|p| {
        let mut p = p.borrow_mut();
        for (i, s) in slaves.into_iter().enumerate() {
            p.insert(key(plan, i, mode), s);
        }
    });
}

/// The outcome of [`execute`]: metrics.json, and the error if the run stopped early.
pub struct RunReport<M> {
    pub metrics: RunMetrics<M>,
    pub error: Option<anyhow::Error>,
}

/// Runs `plan` into `out` (created if needed); `hook` computes its metrics from the plan's
/// probes (the plan must have been built with `hook`'s probes).
pub fn execute<H: Hook>(
    plan: &Plan,
    mode: Mode,
    out: &Path,
    reuse: bool,
    hook: &H,
) -> Result<RunReport<H::Metrics>> {
    execute_output(plan, mode, out, reuse, Output::default(), hook)
}

/// [`execute`], writing the recorded variables as `traces` says.
pub fn execute_traced<H: Hook>(
    plan: &Plan,
    mode: Mode,
    out: &Path,
    reuse: bool,
    traces: Traces,
    hook: &H,
) -> Result<RunReport<H::Metrics>> {
    let output = Output {
        traces,
        ..Output::default()
    };
    execute_output(plan, mode, out, reuse, output, hook)
}

/// [`execute`], writing into `out` only what `output` says (`out` is created only when
/// something is written).
pub fn execute_output<H: Hook>(
    plan: &Plan,
    mode: Mode,
    out: &Path,
    reuse: bool,
    output: Output,
    hook: &H,
) -> Result<RunReport<H::Metrics>> {
    execute_full(plan, mode, out, reuse, Profiling::Off, output, hook)
}

/// [`execute`], measuring what `profile` asks for ([`RunMetrics::profile`]).
pub fn execute_with<H: Hook>(
    plan: &Plan,
    mode: Mode,
    out: &Path,
    reuse: bool,
    profile: Profiling,
    hook: &H,
) -> Result<RunReport<H::Metrics>> {
    execute_full(plan, mode, out, reuse, profile, Output::default(), hook)
}

fn execute_full<H: Hook>(
    plan: &Plan,
    mode: Mode,
    out: &Path,
    reuse: bool,
    profile: Profiling,
    output: Output,
    hook: &H,
) -> Result<RunReport<H::Metrics>> {
    if output.writes_files() {
        std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    }
    if output.run_files == RunFiles::All {
        write_json(&out.join("run.json"), &run_json(plan))?;
    }
    crate::fmu_log::install();
    crate::fmu_log::clear();
    let wall = Instant::now();
    let mut slaves = instantiate(plan, mode, reuse)?;
    let names: Vec<String> = plan.columns.iter().map(|c| c.name.clone()).collect();
    let rows = usize::try_from(plan.steps).map_or(usize::MAX, |n| n.saturating_add(1));
    let file = output.traces.file_name(&plan.output).map(|f| out.join(f));
    let mut recorder = match (output.traces, &file) {
        (Traces::Csv, Some(path)) => Recorder::create(path, &names, rows)?,
        (Traces::Arrow, Some(path)) => Recorder::create_arrow(path, &names, rows)?,
        _ => Recorder::discard(&names),
    };
    let result = master::simulate(plan, &mut slaves, &mut recorder, profile);
    // The rows kept so far are written whether or not the run completed.
    recorder.finish()?;
    let write_time = recorder.write_seconds();
    drop(recorder);
    let (outcome, error) = match result {
        Ok(o) => (o, None),
        Err(stopped) => (stopped.outcome, Some(stopped.error)),
    };
    if error.is_none() && reuse {
        keep(plan, mode, slaves);
    } else {
        drop(slaves);
    }
    let wall_time = wall.elapsed().as_secs_f64();
    let sim = plan.stop - plan.start;
    let probes = Probes::new(plan, &outcome.probes);
    let mut m = RunMetrics {
        completed: error.is_none() && outcome.ended.is_none(),
        ended: outcome.ended.clone(),
        steps: plan.steps,
        rows: outcome.rows,
        wall_time,
        loop_time: outcome.loop_seconds,
        write_time,
        real_time_factor: finite(sim / outcome.loop_seconds),
        wall_real_time_factor: finite(sim / wall_time),
        steps_per_second: finite(plan.steps as f64 / outcome.loop_seconds),
        profile: (profile != Profiling::Off).then(|| {
            let by_instance = |seconds: &[f64]| -> BTreeMap<String, f64> {
                plan.instances
                    .iter()
                    .zip(seconds)
                    .map(|(i, s)| (i.name.clone(), *s))
                    .collect()
            };
            let exchange = match profile {
                Profiling::Exchange => by_instance(&outcome.exchange_seconds),
                _ => BTreeMap::new(),
            };
            Profile {
                do_step: by_instance(&outcome.step_seconds),
                master: outcome.loop_seconds
                    - outcome.step_seconds.iter().sum::<f64>()
                    - exchange.values().sum::<f64>(),
                exchange,
            }
        }),
        error: error.as_ref().map(|e| format!("{e:#}")),
        checks: Vec::new(),
        metrics: hook.metrics(plan, &probes),
    };
    if !plan.checks.is_empty() {
        // The checks read metrics.json's keys: the metrics as JSON, once per run with checks.
        let json = serde_json::to_value(&m).expect("metrics serialize");
        let times: Vec<f64> = plan.times().collect();
        m.checks = plan
            .checks
            .iter()
            .map(|c| check::evaluate(c, |k| times[k], |k| probes.column(k), &json))
            .collect();
    }
    if output.run_files == RunFiles::All {
        write_json(&out.join("metrics.json"), &m)?;
    }
    Ok(RunReport { metrics: m, error })
}

/// Fails when a metric check of `plan` names a key that metrics.json of `H` does not have.
pub fn check_metric_keys<H: Hook>(plan: &Plan) -> Result<()> {
    let json =
        serde_json::to_value(RunMetrics::<H::Metrics>::default()).expect("metrics serialize");
    let problems: Vec<String> = plan
        .checks
        .iter()
        .filter_map(|c| check::metric_exists(c, &json).err())
        .collect();
    if !problems.is_empty() {
        anyhow::bail!("{}", problems.join("\n"));
    }
    Ok(())
}

/// One mode's measurements in [`bench`].
#[derive(Clone, Debug, serde::Serialize)]
pub struct BenchMode {
    /// Medians over the repetitions (s): the whole run, the stepping loop, and formatting
    /// and writing results.csv (see the metrics module).
    pub wall_time: f64,
    pub loop_time: f64,
    pub write_time: f64,
    /// The co-simulation's (of `loop_time`) and the whole run's (of `wall_time`).
    pub real_time_factor: f64,
    pub wall_real_time_factor: f64,
    /// Of the runs profiled with [`Profiling::Steps`]: the loop time, the seconds in each
    /// instance's steps and in the rest of the loop (medians).
    pub profiled_loop_time: f64,
    pub do_step: Vec<(String, f64)>,
    pub master: f64,
    /// The master's share of the plain runs: their `loop_time` minus the instances' steps
    /// of the runs profiled by steps, each less the one clock read its lap includes
    /// (`master` includes the clock reads' cost and their pipeline stalls).
    pub master_unprofiled: f64,
    /// Of the runs profiled with [`Profiling::Exchange`] (medians): the loop time, the
    /// seconds in each instance's fmi2Get*/fmi2Set* calls of the exchange (the FMU's side of
    /// `master`), and the master's own rest (copies, sources, recording, the clock reads).
    pub exchange_profiled_loop_time: f64,
    pub exchange: Vec<(String, f64)>,
    pub master_own: f64,
}

/// The cost of one clock read of the profiler (`Instant::now`), the median of five batches:
/// each profiled interval of [`bench`] includes one.
fn clock_read_seconds() -> f64 {
    const READS: u32 = 100_000;
    median(
        (0..5)
            .map(|_| {
                let start = Instant::now();
                let mut last = start;
                for _ in 0..READS {
                    last = std::hint::black_box(Instant::now());
                }
                (last - start).as_secs_f64() / f64::from(READS)
            })
            .collect(),
    )
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// `cosim bench`: runs `plan` `repeat` times in FMI mode and, when every model is linked, in
/// native mode (alternating, on this thread), and reports medians, the cost split and the
/// FMI/native ratio; also checks that both modes wrote identical results. Each repetition runs
/// each mode three times: profiled by steps (the split between the instances' steps and the
/// master), profiled by exchange (the split of the master's time between the FMUs' get/set
/// calls and its own work; its clock reads slow the loop more), then plain (the timings and
/// ratios), so that the timed run follows a run of the same mode (the first run after the
/// other mode's was up to 20% slower here: colder caches and branch predictors).
pub fn bench<H: Hook>(plan: &Plan, out: &Path, repeat: usize, hook: &H) -> Result<Json> {
    let native_ok = plan.instances.iter().all(|i| {
        crate::native::registered().contains(&i.fmu.description.model_identifier.as_str())
    });
    let modes: Vec<Mode> = if native_ok {
        vec![Mode::Fmi, Mode::Native]
    } else {
        vec![Mode::Fmi]
    };
    let profilings = [Profiling::Steps, Profiling::Exchange, Profiling::Off];
    let mut samples: HashMap<(Mode, Profiling), Vec<RunMetrics<_>>> = HashMap::new();
    for _ in 0..repeat.max(1) {
        for &mode in &modes {
            for profile in profilings {
                let dir = out.join(format!("{mode:?}").to_lowercase());
                let r = execute_with(plan, mode, &dir, false, profile, hook)?;
                if let Some(e) = r.error {
                    return Err(e.context(format!("benchmark run ({mode:?})")));
                }
                samples.entry((mode, profile)).or_default().push(r.metrics);
            }
        }
    }
    let clock_read = clock_read_seconds();
    let summarize = |mode: Mode| {
        type Metrics<H> = RunMetrics<<H as Hook>::Metrics>;
        let of = |p: Profiling, f: &dyn Fn(&Metrics<H>) -> f64| {
            median(samples[&(mode, p)].iter().map(f).collect())
        };
        let profile = |m: &Metrics<H>| m.profile.clone().unwrap_or_default();
        let per_instance = |p: Profiling, part: fn(&Profile) -> &BTreeMap<String, f64>| {
            plan.instances
                .iter()
                .map(|i| {
                    let s = of(p, &|m| {
                        part(&profile(m)).get(&i.name).copied().unwrap_or(0.0)
                    });
                    (i.name.clone(), s)
                })
                .collect()
        };
        let plain = |f: &dyn Fn(&Metrics<H>) -> f64| of(Profiling::Off, f);
        let do_step: Vec<(String, f64)> = per_instance(Profiling::Steps, |p| &p.do_step);
        let laps = plan.steps as f64 * plan.instances.len() as f64;
        let steps = do_step.iter().map(|(_, s)| s).sum::<f64>() - laps * clock_read;
        BenchMode {
            wall_time: plain(&|m| m.wall_time),
            loop_time: plain(&|m| m.loop_time),
            write_time: plain(&|m| m.write_time),
            real_time_factor: plain(&|m| m.real_time_factor.unwrap_or(0.0)),
            wall_real_time_factor: plain(&|m| m.wall_real_time_factor.unwrap_or(0.0)),
            profiled_loop_time: of(Profiling::Steps, &|m| m.loop_time),
            master: of(Profiling::Steps, &|m| profile(m).master),
            master_unprofiled: plain(&|m| m.loop_time) - steps,
            do_step,
            exchange_profiled_loop_time: of(Profiling::Exchange, &|m| m.loop_time),
            exchange: per_instance(Profiling::Exchange, |p| &p.exchange),
            master_own: of(Profiling::Exchange, &|m| profile(m).master),
        }
    };
    let fmi = summarize(Mode::Fmi);
    let mut report = json!({
        "steps": plan.steps,
        "simulated_time": plan.stop - plan.start,
        "repeat": repeat.max(1),
        "clock_read": clock_read,
        "fmi": fmi,
    });
    if native_ok {
        let native = summarize(Mode::Native);
        report["fmi_over_native"] = json!(fmi.loop_time / native.loop_time);
        let a = std::fs::read(out.join("fmi").join(&plan.output))?;
        let b = std::fs::read(out.join("native").join(&plan.output))?;
        report["identical_results"] = json!(a == b);
        report["native"] = json!(native);
    } else {
        report["native"] = Json::Null;
    }
    write_json(&out.join("bench.json"), &report)?;
    Ok(report)
}
